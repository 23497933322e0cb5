#!/usr/bin/env python3
"""Where a run's hourglass energy sits (doc/formulation.md, "Hourglass
control"; doc/running.md, "VTU fields"): for each snapshot of a run's
solution.pvd, the hourglass energy of the one-point hexahedra against the
work of their stress, in total, in the cells that have yielded and by
equivalent plastic strain, and how much of it the cells with the most hold.

    hourglass_share.py OUTPUT_DIR [--snapshots 1,2] [--series solution]

The snapshots need the VTU fields hourglass_energy, internal_energy and
eps_eq (per unit volume; 'VTU fields = all' has them). Reads deal.II's
compressed binary VTU pieces directly; needs numpy."""
import argparse
import base64
import os
import re
import struct
import sys
import zlib

from matplotlib_python import ensure_matplotlib

TYPES = {"Float32": "f", "Float64": "d", "Int32": "i", "UInt32": "I", "Int64": "q", "UInt8": "B"}


def data_arrays(path):
    """The arrays of a deal.II VTU piece, by name ('points' for the coordinates)."""
    text = open(path).read()
    arrays = {}
    pattern = r'<DataArray type="(\w+)"(?: Name="([^"]*)")?[^>]*format="binary">\s*(\S+)\s*</DataArray>'
    for kind, name, blob in re.findall(pattern, text):
        # A zlib-compressed array: a base64 header of four UInt32 (one block:
        # count, block size, last block size, compressed size), then the data.
        header = base64.b64decode(blob[:24])
        if struct.unpack("<I", header[:4])[0] != 1:
            sys.exit("%s: arrays of more than one compressed block are not read" % path)
        raw = zlib.decompress(base64.b64decode(blob[24:]))
        code = TYPES[kind]
        arrays[name or "points"] = struct.unpack("<%d%s" % (len(raw) // struct.calcsize(code), code), raw)
    return arrays


def hexahedron_volumes(np, points, connectivity):
    """Volumes of VTK-ordered hexahedra, from five tetrahedra each."""
    x = points[connectivity]
    volume = np.zeros(len(x))
    for a, b, c, d in ((0, 1, 3, 4), (1, 2, 3, 6), (1, 4, 5, 6), (3, 4, 6, 7), (1, 3, 4, 6)):
        volume += np.abs(np.einsum("ij,ij->i", x[:, b] - x[:, a],
                                   np.cross(x[:, c] - x[:, a], x[:, d] - x[:, a]))) / 6
    return volume


def snapshot(np, pvtu):
    """Per cell: volume, hourglass and stress work [J], eps_eq, over every piece of @p pvtu."""
    folder = os.path.dirname(pvtu)
    pieces = re.findall(r'<Piece Source="([^"]+)"', open(pvtu).read())
    columns = {"volume": [], "hourglass": [], "internal": [], "eps_eq": []}
    for piece in pieces:
        a = data_arrays(os.path.join(folder, piece))
        for field in ("hourglass_energy", "internal_energy", "eps_eq"):
            if field not in a:
                sys.exit("%s has no field '%s' (set 'Output/VTU fields' to include it)" % (piece, field))
        points = np.array(a["points"]).reshape(-1, 3)
        connectivity = np.array(a["connectivity"]).reshape(-1, 8)
        volume = hexahedron_volumes(np, points, connectivity)
        # Cell data are written at the cell's vertices: read the first.
        first = connectivity[:, 0]
        columns["volume"].append(volume)
        columns["hourglass"].append(np.array(a["hourglass_energy"])[first] * volume)
        columns["internal"].append(np.array(a["internal_energy"])[first] * volume)
        columns["eps_eq"].append(np.array(a["eps_eq"])[first])
    return {k: np.concatenate(v) for k, v in columns.items()}


def report(np, name, time, cells):
    hg, ie, eps = cells["hourglass"], cells["internal"], cells["eps_eq"]
    total = hg.sum()
    print("%s (t = %s s): %d cells; hourglass %.4g J, stress work %.4g J, hourglass / stress work %.3f"
          % (name, time, len(hg), total, ie.sum(), total / ie.sum() if ie.sum() else float("nan")))
    if total <= 0:
        return
    order = np.argsort(-hg)
    for n in (4, 10, 100):
        if n <= len(hg):
            top = order[:n]
            print("  the %3d cells with the most hold %5.1f %% (hourglass / stress work there %.2f)"
                  % (n, 100 * hg[top].sum() / total, hg[top].sum() / max(ie[top].sum(), 1e-300)))
    for low, high in ((0, 0), (0, 0.01), (0.01, 0.05), (0.05, float("inf"))):
        cells_in = (eps == 0) if high == 0 else (eps > low) & (eps <= high)
        label = "eps_eq = 0 (elastic)" if high == 0 else "eps_eq in (%g, %g]" % (low, high)
        print("  %-24s %6d cells: %5.1f %% of the hourglass energy, hourglass / stress work %.2f"
              % (label, cells_in.sum(), 100 * hg[cells_in].sum() / total,
                 hg[cells_in].sum() / max(ie[cells_in].sum(), 1e-300)))


def main():
    import numpy as np
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("output_dir")
    parser.add_argument("--series", default="solution", help="the .pvd series (default solution)")
    parser.add_argument("--snapshots", default="", help="indices of the snapshots, e.g. 1,2 (default all)")
    args = parser.parse_args()
    pvd = os.path.join(args.output_dir, args.series + ".pvd")
    if not os.path.exists(pvd):
        sys.exit("no %s" % pvd)
    entries = re.findall(r'<DataSet timestep="([^"]+)"[^>]*file="([^"]+)"', open(pvd).read())
    chosen = [int(i) for i in args.snapshots.split(",")] if args.snapshots else range(len(entries))
    for i in chosen:
        time, name = entries[i]
        report(np, name, time, snapshot(np, os.path.join(args.output_dir, name)))


if __name__ == "__main__":
    ensure_matplotlib("hourglass_share.py")
    main()
