#!/usr/bin/env bash
# Builds TopMod with warnings as errors and runs every test (what CI runs).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/check_format.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTOPMOD_WERROR=ON -DTOPMOD_BUILD_BENCH=OFF
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"

# The GUI-free tests again under AddressSanitizer and UndefinedBehaviorSanitizer (clang -O1,
# a second build tree), then the fuzz targets: their corpora and regression inputs
# replayed, and a short fixed-seed run of each (scripts/run_fuzz.sh).
CC=clang CXX=clang++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" -DTOPMOD_SANITIZE=address,undefined -DTOPMOD_FUZZ=ON \
  -DTOPMOD_BUILD_GUI=OFF -DTOPMOD_BUILD_BENCH=OFF
cmake --build build-asan -j"$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:suppressions=$PWD/tests/sanitizer/asan.supp"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$PWD/tests/sanitizer/ubsan.supp"
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -LE "gui|slow|external"
bash scripts/run_fuzz.sh build-asan
