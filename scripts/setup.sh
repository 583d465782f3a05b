#!/usr/bin/env bash
# Installs every Debian 12 package FetalPrint needs to build, test and run. Idempotent: skips what is there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  zlib1g-dev libminizip-dev libmeshoptimizer-dev
  libgdcm-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libglm-dev
  libosmesa6-dev libegl-dev
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-l10n-tools qt6-translations-l10n
  clang libclang-rt-14-dev
  xvfb xauth x11-apps imagemagick xdotool appstream
  admesh prusa-slicer f3d
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${missing[*]}"
as_root=()
if [ "$(id -u)" -ne 0 ]; then as_root=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
