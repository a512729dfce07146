#!/usr/bin/env bash
# Installs every Debian package that building, testing and running TopMod needs,
# but only when something is missing (a second run costs a few dpkg queries).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libgtest-dev libgmock-dev libbenchmark-dev
  libfltk1.3-dev libgl-dev libosmesa6-dev libglm-dev libtinygltf-dev libstb-dev
  xvfb xdotool imagemagick x11-utils
  desktop-file-utils
  assimp-utils
  blender python3 python3-numpy
  clang-format
  clang libclang-rt-14-dev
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

# The Khronos glTF validator (npm, a test tool), pinned by tests/tools/package*.json,
# installed into tests/tools/node_modules only when that version is not there yet.
repo="$(cd "$(dirname "$0")/.." && pwd)"
validator_version="2.0.0-dev.3.10"
installed=""
if [ -f "$repo/tests/tools/node_modules/gltf-validator/package.json" ]; then
  installed="$(sed -n 's/^ *"version": *"\([^"]*\)".*/\1/p' "$repo/tests/tools/node_modules/gltf-validator/package.json" | head -n1)"
fi
if [ "$installed" != "$validator_version" ]; then
  echo "setup: installing gltf-validator@$validator_version into tests/tools"
  npm install --prefix "$repo/tests/tools" --save-exact --no-audit --no-fund "gltf-validator@$validator_version"
fi
