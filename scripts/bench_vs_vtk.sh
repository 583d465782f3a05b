#!/usr/bin/env bash
# FetalPrint against the VTK pipeline a user would script instead (issue 9), on the 300³ phantom:
# installs python3-vtk9 (benchmark only: never needed to build, run or test), builds a Release tree in
# build-bench/, generates the phantom, runs both alternately RUNS times (default 5), prints medians, the ratio
# and peak RSS. Usage: scripts/bench_vs_vtk.sh [SIZE] (default 300); FP_ARGS="--no-decimate" passes options to
# fetalprint-cli (by default a surface whose STL would exceed 50 MB is decimated, which VTK's pipeline does not do).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
if ! /usr/bin/python3 -c "import vtkmodules" 2>/dev/null; then
  as_root=(); if [ "$(id -u)" -ne 0 ]; then as_root=(sudo); fi
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends python3-vtk9
fi
BUILD_DIR=build-bench BUILD_TYPE=Release scripts/build.sh -DFETALPRINT_BUILD_APP=OFF -DFETALPRINT_BUILD_TESTS=OFF \
  -DFETALPRINT_BUILD_BENCHMARKS=OFF >/dev/null
size=${1:-300}
volume=build-bench/phantom-$size.mha
[ -f "$volume" ] || build-bench/src/tools/fetalprint-phantom --size "$size" --raw -o "$volume" >/dev/null
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
/usr/bin/python3 bench/vs_vtk.py --cli build-bench/src/cli/fetalprint-cli --input "$volume" --threshold 60 \
  --runs "${RUNS:-5}" --cli-args="${FP_ARGS:-}"
