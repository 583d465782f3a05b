#!/usr/bin/env bash
# Sets up, builds and runs the main job on the bundled sample (data/sample-fetus.mha):
#  - on a desktop (DISPLAY or WAYLAND_DISPLAY set): opens the FetalPrint window with the sample loaded;
#    Export writes the STL next to the program (build/src/app/);
#  - headless: converts the sample with the command line to out/sample-fetus.stl and prints where it went
#    (scripts/screenshot.sh shows the window under Xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec build/src/app/fetalprint data/sample-fetus.mha "$@"
fi
echo "run: no display; converting the sample with fetalprint-cli instead of opening the window"
mkdir -p out
exec build/src/cli/fetalprint-cli convert data/sample-fetus.mha -o out/sample-fetus.stl "$@"
