#!/usr/bin/env bash
# Regenerates bench/RESULTS.md from the experiments' outputs: the paper's matrix for both back ends, the
# CARMEN real-log protocol, leg_tracker's moving-robot tracking benchmark and the whole-run speed, then
# appends the hand-recorded blocks of bench/experiments/recorded_results.md (not regenerated).
# Usage: bench/experiments/results.sh [OUT=out/results] [SEEDS=5]
# Environment: MWF (the mwf binary, default build/bench/cli/mwf), SHARED (default ../shared: the real
# data; parts whose data is absent are skipped and say so), CARMEN_SEEDS (default SEEDS), CARMEN_GRAPH
# (default 1: 0 leaves out the graph back end on the CARMEN logs), RESULTS (default bench/RESULTS.md).
# Writes OUT/matrix/<slam>/, OUT/carmen/<slam>.txt (+ run folders), OUT/tracking/, OUT/speed/, OUT/parts.txt.
set -euo pipefail
[ -n "${MWF:-}" ] && MWF=$(readlink -m "$MWF")
[ -n "${SHARED:-}" ] && SHARED=$(readlink -m "$SHARED")
cd "$(dirname "$0")/../.."
OUT=${1:-out/results}
SEEDS=${2:-5}
CARMEN_SEEDS=${CARMEN_SEEDS:-$SEEDS}
CARMEN_GRAPH=${CARMEN_GRAPH:-1}
RESULTS=${RESULTS:-bench/RESULTS.md}
export MWF=${MWF:-$PWD/build/bench/cli/mwf}
export SHARED=${SHARED:-../shared}
[ -x "$MWF" ] || bash scripts/build.sh
# The matrix must be the default one: no WORLDS / PEOPLE / SET from the caller's environment.
unset WORLDS PEOPLE SET

# What was measured with what: recorded before the runs (the tree may change while they run).
commit=$(git rev-parse --short HEAD)
[ -z "$(git status --porcelain)" ] || commit="$commit dirty"
started=$(date -u '+%Y-%m-%d %H:%M UTC')
load=$(cut -d' ' -f1-3 /proc/loadavg)
t0=$(date +%s)

case "$OUT" in ""|.|./|/|..) echo "results.sh: OUT='$OUT' would remove more than the outputs" >&2; exit 1 ;; esac
rm -rf "$OUT"
mkdir -p "$OUT"
parts="$OUT/parts.txt"   # one line per part: NAME SECONDS, or NAME skipped: WHY
: > "$parts"
part_time() { echo "$1 $(( $(date +%s) - $2 ))" >> "$parts"; }
skip() { echo "$1 skipped: $2" >> "$parts"; echo "results.sh: $1 skipped: $2" >&2; }

for slam in rbpf graph; do
  echo "results.sh: paper matrix, $slam, $SEEDS seeds" >&2
  t=$(date +%s)
  mkdir -p "$OUT/matrix"
  bash bench/experiments/paper_matrix.sh "$slam" "$SEEDS" "$OUT/matrix" 2 > "$OUT/matrix/$slam.log" 2>&1 ||
    { echo "results.sh: paper_matrix.sh $slam failed, see $OUT/matrix/$slam.log" >&2; exit 1; }
  part_time "matrix_$slam" "$t"
done

carmen_slams=rbpf
[ "$CARMEN_GRAPH" = 0 ] || carmen_slams="rbpf graph"
if [ -d "$SHARED/data/carmen" ]; then
  for slam in $carmen_slams; do
    echo "results.sh: CARMEN logs, $slam, $CARMEN_SEEDS seeds" >&2
    t=$(date +%s)
    mkdir -p "$OUT/carmen"
    bash bench/experiments/carmen_seeds.sh "$slam" "$CARMEN_SEEDS" "bench/carmen_slam/carmen_$slam.yaml" \
      "$OUT/carmen/$slam" 2 > "$OUT/carmen/$slam.txt" 2> "$OUT/carmen/$slam.err" ||
      { echo "results.sh: carmen_seeds.sh $slam failed, see $OUT/carmen/$slam.err" >&2; exit 1; }
    part_time "carmen_$slam" "$t"
  done
else
  skip carmen "no $SHARED/data/carmen"
fi

zip="$SHARED/data/leg_tracker_benchmarks/general_tracking_moving_1.bag.zip"
if [ -f "$zip" ]; then
  echo "results.sh: leg_tracker benchmark" >&2
  t=$(date +%s)
  mkdir -p "$OUT/tracking"
  python3 -m zipfile -e "$zip" "$OUT/tracking"
  bag="$OUT/tracking/general_tracking_moving_1.bag"
  [ -f "$bag" ] || { echo "results.sh: $zip holds no general_tracking_moving_1.bag" >&2; exit 1; }
  args=(--scan-topic /scan --odom-topic /odom --truth-topic /ground_truth_people_tracks --min-angle-deg -80 --max-angle-deg 12)
  "$MWF" eval-tracking "$bag" "${args[@]}" --json "$OUT/tracking/defaults.json" > "$OUT/tracking/defaults.log" 2>&1
  "$MWF" eval-tracking "$bag" "${args[@]}" --config worlds/params/tracker_paper.yaml \
    --json "$OUT/tracking/paper_rules.json" > "$OUT/tracking/paper_rules.log" 2>&1
  rm -f "$bag"
  part_time tracking "$t"
else
  skip tracking "no $zip"
fi

# Whole closed-loop runs, one at a time on one core (core 0).
echo "speed_load $(cut -d' ' -f1-3 /proc/loadavg | tr ' ' /)" >> "$parts"   # other work slows these runs
for slam in rbpf graph; do
  echo "results.sh: whole-run speed, $slam" >&2
  t=$(date +%s)
  for k in 1 2 3; do
    out="$OUT/speed/$slam/r$k"
    mkdir -p "$out"
    taskset -c 0 "$MWF" run worlds/scenarios/corridor_2_people.yaml --slam "$slam" --seed 1 --no-bag --no-images \
      --out "$out" > "$out.log" 2>&1
  done
  part_time "speed_$slam" "$t"
done

echo "total $(( $(date +%s) - t0 ))" >> "$parts"
python3 bench/experiments/results_md.py "$OUT" --commit "$commit" --date "$started" --load "$load" \
  --seeds "$SEEDS" --carmen-seeds "$CARMEN_SEEDS" --shared "$SHARED" \
  --recorded bench/experiments/recorded_results.md > "$RESULTS.tmp"
mv "$RESULTS.tmp" "$RESULTS"
echo "results.sh: wrote $RESULTS ($(( $(date +%s) - t0 )) s)" >&2
