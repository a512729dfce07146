#!/usr/bin/env bash
# Builds TopMod with warnings as errors and runs every test (what CI runs): the GCC build
# and all its tests, then the same libraries, CLI and GUI-free tests built by clang under
# AddressSanitizer and UndefinedBehaviorSanitizer (build-asan, zero reports allowed), then
# the fuzz targets' corpora, regression inputs and short fixed-seed runs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/check_format.sh
jobs="$(nproc)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTOPMOD_WERROR=ON -DTOPMOD_BUILD_BENCH=OFF
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

# The sanitizer build: clang -O1, no GUI (it needs an X server) and no benchmarks.
CC=clang CXX=clang++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DTOPMOD_SANITIZE=address,undefined -DTOPMOD_FUZZ=ON -DTOPMOD_BUILD_GUI=OFF -DTOPMOD_BUILD_BENCH=OFF
cmake --build build-asan -j"$jobs"
supp="$PWD/tests/sanitizer"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:suppressions=$supp/asan.supp"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE "gui|slow"
bash scripts/run_fuzz.sh build-asan

# The threaded passes under ThreadSanitizer: clang, only the libraries those tests need and
# only their test executable (a short stage; TOPMOD_THREADS is left to the tests, which
# force one and two threads themselves).
CC=clang CXX=clang++ cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DTOPMOD_SANITIZE=thread -DTOPMOD_BUILD_GUI=OFF -DTOPMOD_BUILD_BENCH=OFF
cmake --build build-tsan -j"$jobs" --target remesh_thread_tests
TSAN_OPTIONS="halt_on_error=1" ctest --test-dir build-tsan --output-on-failure -j"$jobs" -R "^StepThreads\."
