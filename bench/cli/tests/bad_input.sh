#!/bin/sh
# Bad input to `mwf validate` and `mwf slam`: an invalid world is reported without an "ok" first; a
# log with no usable scan, or with a NaN timestamp, is a clear error and writes nothing.
# Usage: bad_input.sh MWF WORK_DIR
set -u
mwf=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
printf 'name: w\nwalls: 5\n' > "$work/world.yaml"
if out=$("$mwf" validate "$work/world.yaml" 2>&1); then echo "FAIL: validate accepted: $out"; exit 1; fi
echo "$out" | grep -q "ok" && { echo "FAIL: validate printed ok for a bad world: $out"; exit 1; }
echo "$out" | grep -q "world.yaml:2:" || { echo "FAIL: error does not name the line: $out"; exit 1; }
printf 'FLASER 0 0 0 0 0 0 0 1.0\nFLASER 0 0 0 0 0 0 0 2.0\n' > "$work/empty.log"
if out=$("$mwf" slam "$work/empty.log" --out "$work/empty" 2>&1); then echo "FAIL: slam ran: $out"; exit 1; fi
echo "$out" | grep -q "empty.log: no scan of its 2 was usable" || { echo "FAIL: unclear error: $out"; exit 1; }
[ ! -e "$work/empty/trajectory.txt" ] || { echo "FAIL: a trajectory was written for a log without scans"; exit 1; }
printf 'FLASER 3 1 1 1 0 0 0 0 0 0 1.0\nFLASER 3 1 1 1 0 0 0 0 0 0 nan\n' > "$work/nan.log"
if out=$("$mwf" slam "$work/nan.log" --out "$work/nan" 2>&1); then echo "FAIL: slam ran: $out"; exit 1; fi
echo "$out" | grep -q "nan.log:2: FLASER: expected a finite timestamp, found 'nan'" || { echo "FAIL: unclear error: $out"; exit 1; }
echo ok
