#!/bin/sh
# `mwf run` on a tiny world: the "wrote ..." line lists exactly the files of the run folder (with
# --no-images no PNGs), and a world with a coordinate beyond 1e5 m is rejected by `mwf validate` and
# `mwf run --check` at load time, naming file:line:col and the key, before any run folder exists; so is
# a --gt-map with an out-of-range origin.
# Usage: run_checks.sh MWF WORK_DIR
set -u
mwf=$1 work=$2
rm -rf "$work"
mkdir -p "$work/scenarios"
cat > "$work/room.yaml" <<'YAML'
name: room
walls:
  - name: outer
    closed: true
    points: [[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]]
YAML
printf 'world: ../room.yaml\nduration_s: 0.1\nrobot:\n  type: dingo-d\n  start: [2.0, 2.0, 0.0]\n' > "$work/scenarios/s.yaml"
out=$("$mwf" run "$work/scenarios/s.yaml" --no-bag --no-images --out "$work/run" 2>&1) ||
  { echo "FAIL: run: $out"; exit 1; }
echo "$out"
listed=$(echo "$out" | sed -n 's/^  wrote .*\/ (\(.*\))$/\1/p' | tr ' ' '\n' | sort)
present=$(ls "$work/run" | sort)
[ -n "$listed" ] || { echo "FAIL: no 'wrote' line"; exit 1; }
[ "$listed" = "$present" ] || { echo "FAIL: listed: $listed"; echo "present: $present"; exit 1; }
# A --gt-map whose origin is out of range: rejected by --check, naming its file, line and key.
printf 'P5\n2 2\n255\n\376\376\376\376' > "$work/map.pgm"
printf 'image: map.pgm\nresolution: 0.05\norigin: [1e30, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' \
  > "$work/est.yaml"
if out=$("$mwf" run "$work/scenarios/s.yaml" --check --gt-map "$work/est.yaml" 2>&1); then echo "FAIL: --gt-map accepted: $out"; exit 1; fi
echo "$out" | grep -q "est.yaml:3:.*key 'origin': expected x and y within \[-1e7, 1e7\] metres" ||
  { echo "FAIL: unclear --gt-map error: $out"; exit 1; }
# The fuzzer's world: the same room plus an open wall at x = 1e9.
cat >> "$work/room.yaml" <<'YAML'
  - name: far_away
    points: [[1e9, 0], [1e9, 1]]
YAML
expected="room.yaml:7:15: key 'walls\[1\].points\[0\]\[0\]': expected a coordinate in \[-1e5, 1e5\] m, got '1e9'"
if out=$("$mwf" validate "$work/room.yaml" 2>&1); then echo "FAIL: validate accepted: $out"; exit 1; fi
echo "$out" | grep -q "$expected" || { echo "FAIL: unclear validate error: $out"; exit 1; }
if out=$("$mwf" run "$work/scenarios/s.yaml" --check --out "$work/far" 2>&1); then echo "FAIL: --check accepted: $out"; exit 1; fi
echo "$out" | grep -q "$expected" || { echo "FAIL: unclear run --check error: $out"; exit 1; }
if out=$("$mwf" run "$work/scenarios/s.yaml" --no-bag --out "$work/far" 2>&1); then echo "FAIL: run accepted: $out"; exit 1; fi
[ ! -e "$work/far" ] && [ ! -e "$work/far.partial" ] || { echo "FAIL: a run folder was written"; exit 1; }
echo ok
