#!/usr/bin/env bash
# Installs mwf's Debian 12 build and run dependencies (DESIGN.md "Dependencies") when any is missing.
# Needs root (apt-get); a second call finds everything present and returns at once.
set -euo pipefail
PKGS=(cmake g++ make pkg-config python3
      libbox2d-dev libeigen3-dev liboctomap-dev libyaml-cpp-dev
      googletest libgtest-dev libgmock-dev libbenchmark-dev
      libosmesa6-dev libpng-dev zlib1g-dev libbz2-dev liblz4-dev libnanoflann-dev libceres-dev nlohmann-json3-dev
      libopencv-ml-dev libopencv-core-dev libcli11-dev libspdlog-dev libfmt-dev)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "mwf: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
