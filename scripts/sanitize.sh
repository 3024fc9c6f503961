#!/usr/bin/env bash
# The whole test suite once under AddressSanitizer + UndefinedBehaviorSanitizer (clang, -O1 -g,
# leaks detected), then the fuzzers for SECONDS each (scripts/fuzz.sh), from one sanitized
# build in build-asan/. Fails on any test failure or sanitizer report, printing the report.
#   scripts/sanitize.sh [SECONDS per fuzzer (60); 0: no fuzzing] [LABEL: only the tests of this ctest label]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
only=()
[ -n "${2:-}" ] && only=(-L "$2")
build=build-asan
src=$PWD

mkdir -p $build
cmake -S . -B $build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DCRACKLE_BUILD_TESTS=ON -DCRACKLE_FUZZ=ON \
  > $build/configure.log || { cat $build/configure.log; exit 1; }
cmake --build $build --parallel "$(nproc)"

# Every process of a test (the crackle runs of the CLI tests too) writes its reports to
# reports/<tool>.<pid>, so a report fails the run even where a test expects a non-zero exit.
reports=$PWD/$build/sanitizer-reports
rm -rf "$reports" && mkdir -p "$reports"
# llvm-symbolizer-14 (package llvm-14) turns the stacks of reports into file:line.
export ASAN_SYMBOLIZER_PATH=${ASAN_SYMBOLIZER_PATH:-$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)}
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:exitcode=86:log_path=$reports/asan"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=86:log_path=$reports/ubsan"
export LSAN_OPTIONS="suppressions=$src/tests/fuzz/lsan.supp:print_suppressions=0"
rc=0
# Label asan_slow: tests too slow under ASan, each with its reason where it is labelled.
ctest --test-dir $build --output-on-failure --parallel "$(nproc)" --timeout 900 -LE asan_slow "${only[@]}" || rc=$?
if [ -n "$(ls -A "$reports")" ]; then
  for f in "$reports"/*; do echo "== sanitizer report $f"; cat "$f"; done
  echo "sanitize: sanitizer reports in $reports"
  rc=1
fi
[ "$rc" -eq 0 ] || { echo "sanitize: the sanitized test suite failed"; exit "$rc"; }
echo "sanitize: the tests ran are clean under ASan + UBSan"

[ "$seconds" -eq 0 ] || ./scripts/fuzz.sh $build "$seconds"
