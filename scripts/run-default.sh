#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default scene into out/example1_short: the
# seed's example 1, shortened (hydraulic fracturing from a cased, perforated borehole).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh
./scripts/build.sh -DCRACKLE_BUILD_TESTS=OFF
./build/bin/crackle run configs/hydrofrac/example1_short.yaml --out out/example1_short
