#!/usr/bin/env bash
# The main job: builds mwf, then runs mapping while following in the default scenario (corridor, two
# people: the robot follows the leader while a bystander walks past). First the no-people run of
# the same world makes the paper's ground-truth map (reused while it is newer than the program);
# the people run is scored against it and against the exact world geometry.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
MWF=./build/bench/cli/mwf
GT=out/corridor_no_people/rbpf-filtered-s1
if [ ! -f "$GT/map.yaml" ] || [ "$MWF" -nt "$GT/map.yaml" ]; then
  "$MWF" run worlds/scenarios/corridor_no_people.yaml --slam rbpf --out "$GT"
fi
"$MWF" run worlds/scenarios/corridor_2_people.yaml --slam rbpf --filter on --gt-map "$GT/map.yaml" \
  --out out/corridor_2_people/rbpf-filtered-s1
