#!/usr/bin/env bash
# Remakes the pictures of the "How to make a print" page (ui/help/*.png) from scripts/screenshot.sh's window
# grabs of the bundled sample, scaled to 640 pixels wide: threshold.png before exporting, export.png after.
set -euo pipefail
cd "$(dirname "$0")/.."
shots=$(mktemp -d)
trap 'rm -rf "$shots"' EXIT
OUT_DIR="$shots" scripts/screenshot.sh >/dev/null
convert "$shots/before.png" -resize 640x -strip ui/help/threshold.png
convert "$shots/after.png" -resize 640x -strip ui/help/export.png
ls -l ui/help/*.png
