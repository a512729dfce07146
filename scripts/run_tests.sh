#!/usr/bin/env bash
# Builds TopMod with warnings as errors and runs every test (what CI runs).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/check_format.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTOPMOD_WERROR=ON -DTOPMOD_BUILD_BENCH=OFF
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"

