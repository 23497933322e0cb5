"""Run the calling script with a Python that has matplotlib.

The python3 on PATH may be one without Debian's matplotlib (e.g. a pyenv
interpreter); ensure_matplotlib() then re-runs the script, with the same
arguments, under Debian's /usr/bin/python3 (or /usr/local/bin/python3)."""
import os
import sys


def ensure_matplotlib(what):
    """Return if matplotlib imports; else re-run under a Python that has it, or exit naming @p what."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        for python in ("/usr/bin/python3", "/usr/local/bin/python3"):
            if os.path.exists(python) and os.path.realpath(python) != os.path.realpath(sys.executable):
                os.execv(python, [python] + sys.argv)
        sys.exit("%s needs matplotlib (Debian: apt-get install python3-matplotlib)" % what)
