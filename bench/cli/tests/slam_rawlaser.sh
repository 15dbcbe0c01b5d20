#!/bin/sh
# `mwf slam` on a CARMEN log of the logger's raw lines (RAWLASER1 + ODOM, no poses on the scan lines):
# the first 6000 lines of the real intel log of ../shared/data are rewritten so each FLASER line
# becomes an ODOM line with its odometry pose and time and a RAWLASER1 line with its ranges and the
# same beam geometry (180 beams over 180°). The raw log must give the FLASER log's trajectory bit for
# bit. Exit 77 (skipped) when the log is absent.
# Usage: slam_rawlaser.sh MWF SHARED_DIR WORK_DIR
set -u
mwf=$1 log=$2/data/carmen/intel-corrected.log.gz work=$3
[ -f "$log" ] || { echo "skipped: $log not found (../shared/data absent)"; exit 77; }
mkdir -p "$work"
gzip -dc "$log" | head -6000 > "$work/flaser.log"
awk '
$1 == "PARAM" { print; next }
$1 == "FLASER" {
  n = $2; p = 3 + n; t = $(p + 6)
  printf "ODOM %s %s %s 0 0 0 %s host %s\n", $(p + 3), $(p + 4), $(p + 5), t, t
  printf "RAWLASER1 0 -1.5707963267948966 3.1415926535897931 0.017453292519943295 80 0.01 0 %d", n
  for (i = 3; i < 3 + n; i++) printf " %s", $i
  printf " 0 %s host %s\n", t, t
}' "$work/flaser.log" > "$work/raw.log"
scans=$(grep -c '^RAWLASER1' "$work/raw.log")
[ "$scans" -gt 200 ] || { echo "FAIL: only $scans RAWLASER1 lines written"; exit 1; }
for kind in flaser raw; do
  out=$("$mwf" slam "$work/$kind.log" --resolution 0.05 --out "$work/$kind" 2>&1) || { echo "FAIL: $kind run: $out"; exit 1; }
  echo "$out"
  echo "$out" | grep -q "$scans scans (carmen)" || { echo "FAIL: the $kind log did not give $scans scans"; exit 1; }
done
cmp "$work/flaser/trajectory.txt" "$work/raw/trajectory.txt" || { echo "FAIL: the trajectories differ"; exit 1; }
echo "ok: $scans scans, the same trajectory from FLASER and RAWLASER1 + ODOM lines"
