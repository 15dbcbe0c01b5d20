#!/bin/sh
# `mwf track` takes the module parameters as every command does (issue 23): `--set SECTION.KEY=VALUE`
# and `--config FILE` (module sections) reach the detector and tracker, and a bad one stops with an
# error naming the argument or file position. On the real stationary-scanner bag of ../shared/data;
# exit 77 (skipped) when it is absent. Usage: track_params.sh MWF SHARED_DIR WORK_DIR
set -u
mwf=$1 bag=$2/data/leg_tracker_demo/demo_stationary_simple_environment.bag work=$3
[ -f "$bag" ] || { echo "skipped: $bag not found (../shared/data absent)"; exit 77; }
mkdir -p "$work"
"$mwf" track "$bag" --scan-topic /scan --out "$work/default" > "$work/default.log" 2>&1 || { cat "$work/default.log"; exit 1; }
# β = 50 points per cluster: no leg cluster is that large, so nobody is tracked.
"$mwf" track "$bag" --scan-topic /scan --set perception.min_cluster_points=50 --out "$work/set" > "$work/set.log" 2>&1 ||
  { cat "$work/set.log"; exit 1; }
grep -q "people: 0 ids" "$work/set.log" || { echo "FAIL: --set did not reach the detector: $(cat "$work/set.log")"; exit 1; }
grep -q "people: 0 ids" "$work/default.log" && { echo "FAIL: nobody tracked at the defaults"; exit 1; }
printf 'perception:\n  min_cluster_points: 50\n' > "$work/params.yaml"
"$mwf" track "$bag" --scan-topic /scan --config "$work/params.yaml" --out "$work/config" > "$work/config.log" 2>&1 ||
  { cat "$work/config.log"; exit 1; }
cmp -s "$work/set/tracks.csv" "$work/config/tracks.csv" || { echo "FAIL: --config and --set disagree"; exit 1; }
out=$("$mwf" track "$bag" --scan-topic /scan --set tracker.gate_m=-1 2>&1) && { echo "FAIL: a negative gate ran"; exit 1; }
echo "$out" | grep -q "set tracker.gate_m=-1: key 'parameters.tracker.gate_m'" || { echo "FAIL: unclear error: $out"; exit 1; }
echo "ok"
