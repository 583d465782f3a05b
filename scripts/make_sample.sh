#!/usr/bin/env bash
# Regenerates the bundled sample (data/sample-fetus.mha) and its truth mask (data/sample-fetus-truth.mha)
# with fetalprint-phantom, built into BUILD_DIR (default build/). See data/README.md.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=${BUILD_TYPE:-RelWithDebInfo} >/dev/null
fi
cmake --build "$build_dir" -j"${JOBS:-2}" --target fetalprint-phantom
"$build_dir/src/tools/fetalprint-phantom" --size 128 --seed 4 \
  -o data/sample-fetus.mha --truth data/sample-fetus-truth.mha
