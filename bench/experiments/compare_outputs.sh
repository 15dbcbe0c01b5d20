#!/usr/bin/env bash
# Compares two captures of capture_outputs.sh byte for byte: every trajectory (trajectory.tum,
# trajectory.txt), map (map.pgm), run bag (log.bag), tracks.csv and associations.csv under BEFORE must
# exist and be identical under AFTER. Prints each differing or missing file and a count; exits 1 when
# any differs or is missing. Usage: bench/experiments/compare_outputs.sh BEFORE AFTER
set -euo pipefail
B=${1%/}
A=${2%/}
same=0 diff=0 missing=0
while IFS= read -r f; do
  rel=${f#"$B"/}
  if [ ! -f "$A/$rel" ]; then echo "missing $rel"; missing=$((missing + 1))
  elif cmp -s "$f" "$A/$rel"; then same=$((same + 1))
  else echo "differs $rel"; diff=$((diff + 1)); fi
done < <(find "$B" \( -name trajectory.tum -o -name trajectory.txt -o -name map.pgm -o -name log.bag \
                      -o -name tracks.csv -o -name associations.csv \) | sort)
echo "identical $same, differ $diff, missing $missing"
[ "$diff" -eq 0 ] && [ "$missing" -eq 0 ]
