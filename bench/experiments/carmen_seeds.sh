#!/usr/bin/env bash
# Real-log SLAM over several filter seeds (the protocol of ../shared/data/README.md): each CARMEN log is
# degraded once by ../shared/tools/carmen_degrade.py (seed 1), then `mwf slam` runs it with filter seeds
# 1..SEEDS and ../shared/tools/ate.py scores each run against the reference poses.
# Usage: bench/experiments/carmen_seeds.sh [SLAM=rbpf] [SEEDS=10] [CONFIG=bench/carmen_slam/carmen_rbpf.yaml]
#        [OUT=out/carmen_seeds] [JOBS=2]
# Prints one line per log: ATE (m) per seed, min-max, and mean wall time; writes OUT/<log>/s<seed>/.
set -euo pipefail
cd "$(dirname "$0")/../.."
SLAM=${1:-rbpf}
SEEDS=${2:-10}
CONFIG=${3:-bench/carmen_slam/carmen_rbpf.yaml}
OUT=${4:-out/carmen_seeds}
JOBS=${5:-2}
MWF=${MWF:-./build/bench/cli/mwf}
SHARED=${SHARED:-../shared}
[ -d "$SHARED/data/carmen" ] || { echo "no $SHARED/data/carmen: nothing to run" >&2; exit 1; }
[ -x "$MWF" ] || bash scripts/build.sh
mkdir -p "$OUT"
for gz in "$SHARED"/data/carmen/*-corrected.log.gz; do
  log=$(basename "$gz" -corrected.log.gz)
  dir="$OUT/$log"
  mkdir -p "$dir"
  python3 "$SHARED/tools/carmen_degrade.py" "$gz" "$dir/degraded.log" --ref-out "$dir/reference.txt" > /dev/null 2> "$dir/degrade.json"
  seq 1 "$SEEDS" | xargs -P "$JOBS" -I{} bash -c "'$MWF' slam '$dir/degraded.log' --slam '$SLAM' --slam-config '$CONFIG' \
    --resolution 0.05 --seed {} --out '$dir/s{}' > '$dir/s{}.log' 2>&1"
  python3 - "$dir" "$SEEDS" "$log" "$SHARED" <<'PY'
import json, re, subprocess, sys
d, n, log = sys.argv[1], int(sys.argv[2]), sys.argv[3]
ate, wall = [], []
for s in range(1, n + 1):
    out = subprocess.run([sys.executable, sys.argv[4] + "/tools/ate.py", f"{d}/reference.txt", f"{d}/s{s}/trajectory.txt"],
                         capture_output=True, text=True, check=True).stdout
    ate.append(json.loads(out)["ate_rmse_m"])
    wall.append(float(re.search(r"wall ([0-9.]+) s", open(f"{d}/s{s}.log").read()).group(1)))
print(f"{log}: ATE m per seed {' '.join(f'{a:.3f}' for a in ate)} | min {min(ate):.3f} max {max(ate):.3f} "
      f"| mean wall {sum(wall) / len(wall):.1f} s")
PY
done
