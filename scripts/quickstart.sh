#!/usr/bin/env bash
# IceImpact quick start: install what is missing, configure and build
# (Release), then either run the default scenario or the test suite.
#
#   bash scripts/quickstart.sh run     # default scenario, writes output/sphere_rigid_plate_quick/
#   bash scripts/quickstart.sh test    # the whole ctest suite
#
# Idempotent: with everything installed and built it only re-runs.
# Environment: ICE_IMPACT_BUILD_DIR (default build/), ICE_IMPACT_JOBS.
set -euo pipefail

action=${1:-run}
case "$action" in
  run|test) ;;
  *) echo "usage: bash scripts/quickstart.sh run|test" >&2; exit 2 ;;
esac

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ICE_IMPACT_BUILD_DIR:-$root/build}
jobs=${ICE_IMPACT_JOBS:-$(nproc)}

# Debian packages: deal.II (brings Trilinos, p4est, PETSc, Open MPI), the
# build tools, numdiff for the test comparisons, matplotlib for the plots,
# Eigen, deal.II's HTML reference and tutorial sources, and procps (pkill,
# with which the restart test signals the processes under mpirun).
packages=(libdeal.ii-dev libdeal.ii-doc cmake g++ make perl numdiff ccache
          python3 python3-matplotlib python3-numpy libeigen3-dev procps)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q "${missing[@]}"
fi

# Open MPI refuses to run as root unless told so (tests use 2 ranks).
if [ "$(id -u)" -eq 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
export OMPI_MCA_rmaps_base_oversubscribe=1

if [ ! -f "$build/CMakeCache.txt" ]; then
  echo "== configuring (Release) in $build"
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
echo "== building"
cmake --build "$build" -j "$jobs"

cd "$root"
if [ "$action" = run ]; then
  ranks=$(( jobs < 2 ? jobs : 2 ))
  echo "== running the default scenario on $ranks MPI rank(s)"
  mpirun -n "$ranks" "$build/ice-impact" prm/sphere_rigid_plate_quick.prm
else
  echo "== running the test suite"
  cd "$build"
  ctest -j "$jobs" --output-on-failure --label-exclude long
fi
