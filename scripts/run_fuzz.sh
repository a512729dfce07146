#!/usr/bin/env bash
# Replays every fuzz target's corpus (tests/fuzz/corpus/<target>/) and regression inputs
# (tests/fuzz/regressions/<target>/), then fuzzes each target with a fixed seed for a fixed
# number of runs (FUZZ_RUNS, FUZZ_SECONDS cap each). Fails on any finding. Needs a build
# tree configured with -DTOPMOD_FUZZ=ON (scripts/run_tests.sh makes one: build-asan).
#   scripts/run_fuzz.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build-asan}"
runs="${FUZZ_RUNS:-500000}"
seconds="${FUZZ_SECONDS:-15}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
targets=(obj off dlfl gltf glb stl ply png operator_chain)
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
for t in "${targets[@]}"; do
  exe="$build/tests/fuzz/fuzz_$t"
  inputs=()
  for d in "tests/fuzz/corpus/$t" "tests/fuzz/regressions/$t"; do
    [ -d "$d" ] && inputs+=("$d")
  done
  # New inputs the run finds go to a scratch folder, so the tree's corpus stays as committed.
  mkdir -p "$scratch/$t"
  echo "run_fuzz: $t: replaying ${inputs[*]:-nothing}, then $runs runs (at most ${seconds}s), seed 1"
  "$exe" -seed=1 -runs="$runs" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 "$scratch/$t" "${inputs[@]}" 2>"$scratch/$t.log" ||
    { tail -n 60 "$scratch/$t.log"; echo "run_fuzz: $t: FINDING (log above)" >&2; exit 1; }
  grep -E "stat::number_of_executed_units|Done [0-9]+ runs" "$scratch/$t.log" | tail -n 2
done
echo "run_fuzz: ${#targets[@]} targets, no finding"
