#!/bin/sh
# `mwf sim --set`: a simulator override reaches the recorded run (run.yaml, the bag's scan size), a
# section that is not the simulator's and a bad value are clear errors before anything is written.
# Usage: sim_set.sh MWF SOURCE_DIR WORK_DIR
set -u
mwf=$1 src=$2 work=$3
rm -rf "$work"
scenario=$src/worlds/scenarios/l_corridor_corner_occlusion.yaml
out=$("$mwf" sim "$scenario" --set laser.resolution_deg=1.0 --set laser.rate_hz=10 --out "$work/coarse" 2>&1) ||
  { echo "FAIL: sim with --set: $out"; exit 1; }
echo "$out"
grep -q "resolution_deg: 1$" "$work/coarse/run.yaml" || { echo "FAIL: run.yaml does not show resolution_deg 1"; exit 1; }
echo "$out" | grep -q ", 700 scans," || { echo "FAIL: expected 700 scans (70 s at 10 Hz)"; exit 1; }
if out=$("$mwf" sim "$scenario" --set filter.zeta_m=0.3 --out "$work/bad" 2>&1); then echo "FAIL: ran: $out"; exit 1; fi
echo "$out" | grep -q "mwf sim reads only the simulator's sections" || { echo "FAIL: unclear error: $out"; exit 1; }
if out=$("$mwf" sim "$scenario" --set laser.rate_hz=x --out "$work/bad" 2>&1); then echo "FAIL: ran: $out"; exit 1; fi
echo "$out" | grep -q "^mwf: error: --set laser.rate_hz=x: key 'parameters.laser.rate_hz': expected a number, got 'x'" ||
  { echo "FAIL: unclear error: $out"; exit 1; }
[ ! -e "$work/bad" ] || { echo "FAIL: a run folder was written for a bad --set"; exit 1; }
echo ok
