#!/usr/bin/env bash
# Installs dependencies, configures (once) and builds mwf in build/ (Release, warnings as errors).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMWF_WERROR=ON
fi
cmake --build build -j"$(nproc)"
