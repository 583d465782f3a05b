#!/usr/bin/env bash
# Builds the desktop application into BUILD_DIR (default build/) and opens it with the bundled sample
# (data/sample-fetus.mha), or with the files given as arguments. Exports land next to the program
# (BUILD_DIR/src/app/) unless FETALPRINT_EXPORT_DIR names another folder.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=${BUILD_TYPE:-RelWithDebInfo} >/dev/null
fi
cmake --build "$build_dir" -j"${JOBS:-2}" --target fetalprint
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "run_app: no display (DISPLAY and WAYLAND_DISPLAY are unset); run it on a desktop, or use" >&2
  echo "         scripts/screenshot.sh to see the window under Xvfb" >&2
  exit 1
fi
if [ $# -eq 0 ]; then set -- data/sample-fetus.mha; fi
exec "$build_dir/src/app/fetalprint" "$@"
