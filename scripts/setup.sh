#!/usr/bin/env bash
# Installs every Debian package that building, testing and running TopMod needs,
# but only when something is missing (a second run costs a few dpkg queries).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libgtest-dev libgmock-dev libbenchmark-dev
  libfltk1.3-dev libgl-dev libosmesa6-dev libglm-dev libtinygltf-dev libstb-dev
  xvfb xdotool imagemagick x11-utils
  assimp-utils
)
# Node.js and npm (for the glTF validator, a test tool) come from Debian only when the
# machine has none: an npm from elsewhere must not be replaced.
if ! command -v npm >/dev/null 2>&1; then packages+=(nodejs npm); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
