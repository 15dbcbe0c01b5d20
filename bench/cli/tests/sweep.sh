#!/bin/sh
# bench/experiments/sweep.sh end to end on a short scenario without SLAM: a value that is no number
# stops the sweep before any run with the module's message naming the --set argument; a sweep of ζ
# over 0.1 and 0.35 m writes one row per value, and the wider ζ removes more of the people's points.
# Usage: sweep.sh MWF SOURCE_DIR WORK_DIR
set -u
mwf=$1 src=$2 work=$3
rm -rf "$work"
scenario=$src/worlds/scenarios/meeting_room_1_person.yaml
if out=$(MWF=$mwf bash "$src/bench/experiments/sweep.sh" "$scenario" filter.zeta_m "0.2 wide" 1 "$work" 2>&1); then
  echo "FAIL: a sweep with a bad value ran: $out"; exit 1
fi
echo "$out" | grep -q "^mwf: error: --set filter.zeta_m=wide: key 'parameters.filter.zeta_m': expected a number, got 'wide'" ||
  { echo "FAIL: unclear error: $out"; exit 1; }
[ ! -d "$work/meeting_room_1_person/filter.zeta_m/0.2-s1" ] || { echo "FAIL: a run started before the values were checked"; exit 1; }
MWF=$mwf bash "$src/bench/experiments/sweep.sh" "$scenario" filter.zeta_m "0.35 0.1" 1 "$work" 2 -- --slam none ||
  { echo "FAIL: sweep"; exit 1; }
python3 - "$work/meeting_room_1_person/filter.zeta_m/summary.json" <<'PY' || exit 1
import json, sys
s = json.load(open(sys.argv[1]))
v = s["values"]
assert s["key"] == "filter.zeta_m" and sorted(v) == ["0.1", "0.35"], s
narrow, wide = v["0.1"]["filter_recall"][0], v["0.35"]["filter_recall"][0]
assert 0 <= narrow < wide <= 1, (narrow, wide)
assert v["0.35"]["route_completed"] == [True], v["0.35"]
print("ok: recall", narrow, "at zeta 0.1 m,", wide, "at 0.35 m")
PY
