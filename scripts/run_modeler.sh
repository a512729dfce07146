#!/usr/bin/env bash
# Builds TopMod and opens the modeler on the bundled cube (FILE to open another mesh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTOPMOD_BUILD_BENCH=OFF
cmake --build build -j"$(nproc)"
mesh="${1:-assets/cube.obj}"
if [ -x build/topmod ]; then
  exec build/topmod "$mesh"
fi
# Without the modeler (no display toolkit built), show what the CLI sees.
exec build/topmod-cli "$mesh" --stats
