#!/usr/bin/env bash
# The outputs a refactoring must keep bit for bit (issue 23's acceptance list), written by one mwf
# binary: the paper matrix of both back ends at SEEDS seeds, corridor_2_people seeds 1-3 on both back
# ends (with their log.bag), `mwf slam` on the three CARMEN logs with both back ends, `mwf track` on
# the demo bag, `mwf eval-tracking` on leg_tracker's moving-robot benchmark, and `mwf slam --filter on`
# on the demo bag. Compare two captures with compare_outputs.sh.
# Usage: bench/experiments/capture_outputs.sh MWF OUT [SEEDS=5]   (SHARED: default ../shared)
set -euo pipefail
MWF=$(readlink -f "$1")
OUT=$(readlink -m "$2")
SEEDS=${3:-5}
cd "$(dirname "$0")/../.."
SHARED=${SHARED:-../shared}
mkdir -p "$OUT/c2p" "$OUT/carmen"
for slam in rbpf graph; do
  MWF=$MWF bash bench/experiments/paper_matrix.sh "$slam" "$SEEDS" "$OUT/matrix" 2 > "$OUT/matrix_$slam.log" 2>&1
done
jobs=$(mktemp)
for slam in rbpf graph; do for s in 1 2 3; do
  echo "'$MWF' run worlds/scenarios/corridor_2_people.yaml --slam $slam --seed $s --out '$OUT/c2p/$slam-s$s' > '$OUT/c2p/$slam-s$s.log' 2>&1"
done; done > "$jobs"
if [ -d "$SHARED/data/carmen" ]; then
  for log in aces intel freiburg-101; do for slam in rbpf graph; do
    echo "'$MWF' slam '$SHARED/data/carmen/$log-corrected.log.gz' --slam $slam --out '$OUT/carmen/$log-$slam' > '$OUT/carmen/$log-$slam.log' 2>&1"
  done; done >> "$jobs"
else
  echo "capture_outputs.sh: no $SHARED/data/carmen: CARMEN logs skipped" >&2
fi
xargs -P 2 -I{} -d '\n' bash -c '{}' < "$jobs"
rm -f "$jobs"
demo=$SHARED/data/leg_tracker_demo/demo_stationary_simple_environment.bag
if [ -f "$demo" ]; then
  "$MWF" track "$demo" --scan-topic /scan --out "$OUT/track" > "$OUT/track.log" 2>&1
  "$MWF" slam "$demo" --stationary --filter on --out "$OUT/slam_bag" > "$OUT/slam_bag.log" 2>&1
fi
zip=$SHARED/data/leg_tracker_benchmarks/general_tracking_moving_1.bag.zip
if [ -f "$zip" ]; then
  python3 -m zipfile -e "$zip" "$OUT/ltb"
  "$MWF" eval-tracking "$OUT/ltb/general_tracking_moving_1.bag" --scan-topic /scan --odom-topic /odom \
    --truth-topic /ground_truth_people_tracks --min-angle-deg -80 --max-angle-deg 12 --out "$OUT/evaltrack" \
    > "$OUT/evaltrack.log" 2>&1
  rm -rf "$OUT/ltb"
fi
echo "capture_outputs.sh: wrote $OUT"
