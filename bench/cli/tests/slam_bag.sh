#!/bin/sh
# `mwf slam` on the real stationary-scanner bag of ../shared/data (only /scan, no odometry):
# without --stationary it must stop with an error naming the missing topic and the bag's topics;
# with --stationary (and a temporal update, since the scanner never moves) it maps with the people
# filter on; `--set` overrides reach the filter and the back end. Exit 77 (skipped) when the bag is absent.
# Usage: slam_bag.sh MWF SHARED_DIR WORK_DIR
set -u
mwf=$1 bag=$2/data/leg_tracker_demo/demo_stationary_simple_environment.bag work=$3
[ -f "$bag" ] || { echo "skipped: $bag not found (../shared/data absent)"; exit 77; }
mkdir -p "$work"
if out=$("$mwf" slam "$bag" --out "$work/no_odom" 2>&1); then
  echo "FAIL: a bag without odometry ran: $out"; exit 1
fi
echo "$out" | grep -q "no topic '/odom' for the odometry (the bag has: /scan)" || { echo "FAIL: unclear error: $out"; exit 1; }
printf 'temporal_update_s: 0.5\ngrid: {resolution_m: 0.05}\n' > "$work/stationary.yaml"
out=$("$mwf" slam "$bag" --stationary --filter on --slam-config "$work/stationary.yaml" --out "$work/stationary" 2>&1) ||
  { echo "FAIL: --stationary run: $out"; exit 1; }
echo "$out"
python3 "$(dirname "$0")/json_check.py" "$work/stationary/metrics.json" 'm["processed_scans"] == 211' \
  'm["pipeline"]["people_started"] >= 1' || { echo "FAIL: expected 211 processed scans and a person tracked"; exit 1; }
[ -s "$work/stationary/map.pgm" ] || { echo "FAIL: no map written"; exit 1; }
# --set: a bad value or a section the run does not have stops before the bag is read, naming the
# argument; over --slam-config, a wider ζ removes more beams than the default 0.35 m.
out=$("$mwf" slam "$bag" --stationary --filter on --slam-config "$work/stationary.yaml" --set filter.zeta_m=wide --out "$work/bad" 2>&1) &&
  { echo "FAIL: --set filter.zeta_m=wide ran"; exit 1; }
echo "$out" | grep -q "set filter.zeta_m=wide: key 'parameters.filter.zeta_m': expected a number, got 'wide'" || { echo "FAIL: unclear error: $out"; exit 1; }
out=$("$mwf" slam "$bag" --stationary --set filter.zeta_m=0.5 --out "$work/bad" 2>&1) && { echo "FAIL: --set filter.* without --filter on ran"; exit 1; }
echo "$out" | grep -q "the people tracker and filter are off; add --filter on" || { echo "FAIL: unclear error: $out"; exit 1; }
out=$("$mwf" slam "$bag" --stationary --filter on --slam-config "$work/stationary.yaml" --set filter.zeta_m=0.5 --set rbpf.particles=20 \
      --out "$work/wide" 2>&1) || { echo "FAIL: --set run: $out"; exit 1; }
python3 - "$work/wide/metrics.json" "$work/stationary/metrics.json" <<'PY' || exit 1
import json, sys
wide, narrow = (json.load(open(p))["pipeline"]["beams_removed"] for p in sys.argv[1:])
assert wide > narrow, f"FAIL: zeta 0.5 removed {wide} beams, not more than {narrow} at 0.35"
PY
echo "ok"
