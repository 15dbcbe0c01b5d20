#!/bin/sh
# `mwf slam|run --slam graph` on input found by fuzzing: a non-finite --laser-pose or an out-of-range
# --resolution is a clear error naming the option and the key before anything runs; an odometry jump
# to x = 1e9 is a counted jump, not a crash or an unbounded grid; a run too short for the graph back
# end to map a wall ends cleanly with a note instead of failing in the map metric. Both kinds of
# metrics.json report the process's peak memory, and the graph's grid memory.
# Usage: graph_robustness.sh MWF SOURCE_DIR WORK_DIR
set -u
mwf=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
printf 'FLASER 3 1.1 1.2 1.3 0 0 0 0 0 0 1\n' > "$work/one_scan.log"
bad() {  # bad EXPECTED_TEXT ARGS...: the command fails with EXPECTED_TEXT in its message
  expected=$1
  shift
  if out=$("$mwf" "$@" 2>&1); then echo "FAIL: ran: $*: $out"; exit 1; fi
  echo "$out" | grep -qF -- "$expected" || { echo "FAIL: unclear error for $*: $out"; exit 1; }
}
bad "laser_in_base = [nan, 0, 0], expected three finite numbers [x, y, theta]; --laser-pose sets laser_in_base" \
  slam "$work/one_scan.log" --slam graph --laser-pose nan 0 0 --out "$work/a"
bad "laser_in_base = [0, 0, inf]" slam "$work/one_scan.log" --slam graph --laser-pose 0 0 inf --out "$work/a"
bad "submaps.resolution_m = 1e-06, expected a value in [0.001, 1]; --resolution sets map_resolution_m" \
  slam "$work/one_scan.log" --slam graph --resolution 1e-6 --out "$work/b"
bad "submaps.resolution_m = 1e+300" slam "$work/one_scan.log" --slam graph --resolution 1e300 --out "$work/b"
[ ! -e "$work/a" ] && [ ! -e "$work/b" ] || { echo "FAIL: an output folder was written for a bad option"; exit 1; }
# Odometry jumping 1e9 m between two scans.
printf 'FLASER 3 1.1 1.2 1.3 0 0 0 0 0 0 1\nFLASER 3 1.1 1.2 1.3 0 0 0 1e9 0 0 2\n' > "$work/jump.log"
out=$("$mwf" slam "$work/jump.log" --slam graph --out "$work/jump" 2>&1) || { echo "FAIL: jump log: $out"; exit 1; }
check=$(dirname "$0")/json_check.py
python3 "$check" "$work/jump/metrics.json" 'm["odom_jumps"] == 1' 'm["peak_resident_mb"] >= 1' ||
  { echo "FAIL: jump not counted or no peak memory in mwf slam's metrics"; exit 1; }
# A 2 s run of a shipped scenario: the graph back end's first hits are below the occupied threshold.
sed -e "s|^world: \.\./|world: $src/worlds/|" -e 's/^duration_s: .*/duration_s: 2/' \
  "$src/worlds/scenarios/meeting_room_no_people.yaml" > "$work/short.yaml"
out=$("$mwf" run "$work/short.yaml" --slam graph --no-bag --no-images --out "$work/short" 2>&1) ||
  { echo "FAIL: short run: $out"; exit 1; }
echo "$out" | grep -q "map ADNN: not computed, the SLAM map has no occupied cells yet" || { echo "FAIL: no note: $out"; exit 1; }
python3 "$check" "$work/short/metrics.json" 'm["adnn_exact"] is None and m["adnn_note"]' \
  'm["timing"]["peak_resident_mb"] >= 1' 'm["slam_stats"]["grid_memory_mb"] >= 0' ||
  { echo "FAIL: no adnn_note, peak memory of mwf run or grid memory of the graph in metrics.json"; exit 1; }
[ -s "$work/short/trajectory.tum" ] && [ ! -e "$work/short.partial" ] || { echo "FAIL: run folder not finished"; exit 1; }
echo ok
