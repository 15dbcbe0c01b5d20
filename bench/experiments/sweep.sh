#!/usr/bin/env bash
# Parameter sweep over one module parameter (the user's "sweeps of ζ and α"): for each value and
# seed, one `mwf run SCENARIO --set KEY=VALUE --seed S`, then a table of the people filter, tracking,
# map and following metrics per value (mean ± std over seeds).
# Usage: bench/experiments/sweep.sh SCENARIO KEY "V1 V2 ..." [SEEDS=3] [OUT=out/sweeps] [JOBS=2] [-- MWF RUN ARGS...]
#   e.g. bench/experiments/sweep.sh worlds/scenarios/corridor_2_people.yaml filter.zeta_m "0.2 0.35 0.5"
#        bench/experiments/sweep.sh worlds/scenarios/meeting_room_2_people.yaml perception.cluster_distance_m "0.08 0.13 0.2" 3 out/sweeps 2 -- --slam graph
# Writes OUT/<scenario>/<KEY>/<VALUE>-s<S>/ run folders and OUT/<scenario>/<KEY>/summary.md (+ summary.json).
set -euo pipefail
cd "$(dirname "$0")/../.."
if [ $# -lt 3 ]; then sed -n 2,8p "$0"; exit 2; fi
SCENARIO=$1
KEY=$2
VALUES=$3
shift 3
SEEDS=3; OUT=out/sweeps; JOBS=2
for var in SEEDS OUT JOBS; do
  if [ $# -gt 0 ] && [ "$1" != "--" ]; then printf -v "$var" '%s' "$1"; shift; fi
done
if [ $# -gt 0 ] && [ "$1" = "--" ]; then shift; fi
EXTRA=("$@")
MWF=${MWF:-./build/bench/cli/mwf}
[ -x "$MWF" ] || bash scripts/build.sh
# Fail early, with the module's message, on an unknown key or a bad value.
for v in $VALUES; do "$MWF" run "$SCENARIO" --set "$KEY=$v" --check "${EXTRA[@]}" > /dev/null; done
BASE="$OUT/$(basename "$SCENARIO" .yaml)/$KEY"
mkdir -p "$BASE"
jobs_file=$(mktemp)
trap 'rm -f "$jobs_file"' EXIT
for v in $VALUES; do
  for seed in $(seq 1 "$SEEDS"); do
    out="$BASE/$v-s$seed"
    printf '%q ' "$MWF" run "$SCENARIO" --set "$KEY=$v" --seed "$seed" --no-bag --no-images --out "$out" "${EXTRA[@]}" >> "$jobs_file"
    printf '> %q 2>&1 || echo "failed: %q (see %q)"\n' "$out.log" "$out" "$out.log" >> "$jobs_file"
  done
done
xargs -P "$JOBS" -I{} -d '\n' bash -c '{}' < "$jobs_file"
python3 bench/experiments/sweep_summary.py "$BASE" "$KEY" > "$BASE/summary.md"
cat "$BASE/summary.md"
