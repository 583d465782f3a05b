#!/usr/bin/env bash
# Looks at the desktop application without a display: builds it into BUILD_DIR (default build/), starts it under
# Xvfb with the bundled sample, sets the threshold (THRESHOLD, default: the sample's suggested 91; "auto" keeps
# the one the app suggests), waits for the print preview, exports (into a scratch folder) and saves PNGs into
# OUT_DIR (default out/screenshots, ignored by git):
#   before.png        the window with the threshold set and what will print tinted, before exporting
#   during.png        shortly after pressing Export: the per-stage progress
#   after.png         the window after the export: 3D preview, result, stage times
#   after-screen.png  the whole screen, with the result message over the window
# Usage: scripts/screenshot.sh [SCAN]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
out_dir=${OUT_DIR:-out/screenshots}
threshold=${THRESHOLD:-91}
scan=${1:-data/sample-fetus.mha}
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=${BUILD_TYPE:-RelWithDebInfo} >/dev/null
fi
cmake --build "$build_dir" -j"${JOBS:-2}" --target fetalprint
export_dir=$(mktemp -d)
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$export_dir}
trap 'rm -rf "$export_dir"' EXIT
threshold_args=()
if [ "$threshold" != auto ]; then threshold_args=(--threshold "$threshold"); fi
rm -f "$out_dir"/before.png "$out_dir"/during.png "$out_dir"/after.png "$out_dir"/after-screen.png
FETALPRINT_EXPORT_DIR="$export_dir" timeout 600 xvfb-run -a -s "-screen 0 1600x1000x24" \
  "$build_dir/src/app/fetalprint" --screenshots "$out_dir" "${threshold_args[@]}" "$scan"
ls -1 "$out_dir"/*.png
