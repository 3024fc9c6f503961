#!/usr/bin/env bash
# Installs what is missing, builds (with MPI: a run not started by mpirun is the serial code),
# and runs the whole test suite with ctest; then, in one
# ASan + UBSan build, the suite again (the fuzzers' seeds and reproducers with it; the label
# asan_slow left to the Release run) and each fuzzer for 60 s (scripts/sanitize.sh, docs/testing.md).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh --test
./scripts/build.sh -DCRACKLE_BUILD_TESTS=ON -DCRACKLE_MPI=ON  # MPI: tests/mpi runs under mpirun
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600
./scripts/sanitize.sh 60
