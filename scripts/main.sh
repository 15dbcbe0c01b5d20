#!/usr/bin/env bash
# The main job: builds mwf and runs the default scenario, writing its run folder under out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/bench/cli/mwf version
