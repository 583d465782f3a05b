#!/usr/bin/env bash
# Sets up, builds and runs the main job on the bundled sample: converts data/sample-fetus.mha to a print-ready
# STL (written to out/) and prints where it went.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
mkdir -p out
build/src/cli/fetalprint-cli convert data/sample-fetus.mha -o out/sample-fetus.stl "$@"
