#!/usr/bin/env bash
# Replays every fuzz target's corpus (tests/fuzz/corpus/<target>/) and regression inputs
# (tests/fuzz/regressions/<target>/), then fuzzes each target with a fixed seed for a fixed
# number of runs, about 15 s each on the development machine (FUZZ_RUNS overrides them all;
# FUZZ_SECONDS caps each, 60 by default, so a slow machine runs a prefix of the same inputs:
# the outcome never depends on the machine's speed). Fails on any finding. Needs a build
# tree configured with -DTOPMOD_FUZZ=ON (scripts/run_tests.sh makes one: build-asan).
#   scripts/run_fuzz.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build-asan}"
seconds="${FUZZ_SECONDS:-60}"
# Runs per target: about 15 s each here (2-core AMD EPYC, ASan + UBSan).
declare -A runs_of=([obj]=200000 [mtl]=200000 [off]=60000 [dlfl]=90000 [gltf]=60000 [glb]=120000 [stl]=120000
  [ply]=120000 [png]=150000 [operator_chain]=8000)
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
targets=(obj mtl off dlfl gltf glb stl ply png operator_chain)
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
for t in "${targets[@]}"; do
  exe="$build/tests/fuzz/fuzz_$t"
  runs="${FUZZ_RUNS:-${runs_of[$t]}}"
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
