#!/usr/bin/env bash
# Builds everything and runs every test (unit, scenario, real-data) with ctest on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
ctest -j2 --output-on-failure --timeout 900 "$@"
