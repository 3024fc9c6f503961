#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz (built by scripts/sanitize.sh with CRACKLE_FUZZ=ON),
# two at a time, each for SECONDS (default 60), from its seeds and the reproducers of fixed
# bugs. Fails on any crash, leak, UB report, uncaught exception, timeout or out-of-memory,
# printing the reproducer's path and how to replay it.
#   scripts/fuzz.sh [BUILD_DIR (build-asan)] [SECONDS (60)]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-asan}
seconds=${2:-60}
# FUZZ_TARGETS="msh units" runs a subset.
read -r -a targets <<< "${FUZZ_TARGETS:-scene units msh catalog checkpoint}"

# A fixed seed and a fixed number of inputs per target, about a minute each here: the same inputs
# on every run, so that a CI run passes or fails by the code, not by the luck of a random seed
# (a slower machine stops at the time limit, on a prefix of the same inputs). FUZZ_SEED=random
# (0) and a larger FUZZ_RUNS_SCALE explore further, by hand.
seed=${FUZZ_SEED:-1}
[ "$seed" = random ] && seed=0
scale=${FUZZ_RUNS_SCALE:-1}
declare -A runs=([scene]=$((400 * scale)) [units]=$((50000 * scale)) [msh]=$((15000 * scale)) [catalog]=$((30000 * scale))
  [checkpoint]=$((120000 * scale)))
src=$PWD/tests/fuzz

# llvm-symbolizer-14 (package llvm-14) turns the stacks of reports into file:line.
export ASAN_SYMBOLIZER_PATH=${ASAN_SYMBOLIZER_PATH:-$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)}
# A report stops the fuzzer and is written to its log with the input (not to sanitize.sh's
# report folder, hence set here whatever the caller set). Leaks count.
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=suppressions=$src/lsan.supp:print_suppressions=0
export CRACKLE_PLUGIN_PATH= OMP_NUM_THREADS=1

run_one() {
  local t=$1 dir=$build/fuzz/$1
  rm -rf "$dir/corpus" "$dir/artifacts"
  mkdir -p "$dir/corpus" "$dir/artifacts"
  cp "$dir"/seeds/* "$dir/corpus/"
  [ -d "$src/regressions/$t" ] && cp "$src/regressions/$t"/* "$dir/corpus/"
  # -timeout: one input that takes 30 s is unbounded work (issue 11, item 5), not a slow seed.
  local dict=()
  [ -f "$src/$t.dict" ] && dict=(-dict="$src/$t.dict")
  "$build/bin/fuzz_$t" -seed="$seed" -runs="${runs[$t]}" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 \
    -print_final_stats=1 \
    "${dict[@]}" -artifact_prefix="$dir/artifacts/" "$dir/corpus" > "$dir/fuzz.log" 2>&1
}

report() {
  local t=$1 rc=$2 dir=$build/fuzz/$1
  local execs
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/fuzz.log" | tail -1)
  if [ "$rc" -eq 0 ] && [ -z "$(ls -A "$dir/artifacts")" ]; then
    echo "fuzz_$t: ok, ${execs:-?} inputs (seed $seed, at most ${seconds} s)"
    return 0
  fi
  echo "fuzz_$t: FAILED (exit $rc); the end of $dir/fuzz.log:"
  tail -60 "$dir/fuzz.log"
  for f in "$dir"/artifacts/*; do
    [ -e "$f" ] || continue
    echo "fuzz_$t: reproducer $f (replay: $build/bin/fuzz_$t $f)"
  done
  return 1
}

failed=0
for ((i = 0; i < ${#targets[@]}; i += 2)); do
  pair=("${targets[@]:i:2}")
  pids=()
  for t in "${pair[@]}"; do
    run_one "$t" & pids+=($!)
  done
  for k in "${!pair[@]}"; do
    rc=0
    wait "${pids[$k]}" || rc=$?
    report "${pair[$k]}" "$rc" || failed=1
  done
done
exit $failed
