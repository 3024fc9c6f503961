#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default scene into out/default.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh
./scripts/build.sh -DCRACKLE_BUILD_TESTS=OFF
./build/bin/crackle run configs/default.yaml --out out/default
