#!/bin/sh
# bench/experiments/results_md.py on a tiny fake output folder of results.sh: the header, the generated
# tables from the parts that ran, a line for each skipped part, the recorded appendix; and a clear error
# for a folder that is not an output of results.sh.
# Usage: results_md.sh MWF SOURCE_DIR WORK_DIR (MWF unused: the script needs no binary)
set -u
src=$2 work=$3
rm -rf "$work"
mkdir -p "$work/out/matrix/rbpf" "$work/out/tracking" "$work/out/speed/rbpf"
printf 'matrix_rbpf 61\nmatrix_graph skipped: test\ncarmen skipped: no data\ntracking 3\nspeed_rbpf 9\nspeed_graph skipped: test\ntotal 73\n' \
  > "$work/out/parts.txt"
cat > "$work/out/matrix/rbpf/summary.json" <<'J'
{"corridor/2_people/filter_on": {"adnn_no_people_cm": [1.0, 1.2], "adnn_no_people_reverse_cm": [1.1, 1.3]},
 "corridor/2_people/filter_off": {"adnn_no_people_cm": [2.0, 2.2], "adnn_no_people_reverse_cm": [3.0, 3.2]}}
J
echo '| world | fake summary row |' > "$work/out/matrix/rbpf/summary.md"
for c in defaults paper_rules; do
  echo '{"matches": 19, "misses": 114, "false_positives": 4, "id_switches": 0, "mota": 0.112782}' > "$work/out/tracking/$c.json"
done
for k in 1 2 3; do
  mkdir -p "$work/out/speed/rbpf/r$k"
  echo "{\"timing\": {\"real_time_factor\": 4$k.0, \"slam_mean_processed_update_ms\": 30, \"peak_resident_mb\": 150}}" \
    > "$work/out/speed/rbpf/r$k/metrics.json"
done
echo '## Recorded earlier (not regenerated)' > "$work/recorded.md"
py="$src/bench/experiments/results_md.py"
python3 "$py" "$work/out" --commit abc1234 --date 2026-12-25 --seeds 2 --recorded "$work/recorded.md" > "$work/RESULTS.md" ||
  { echo "FAIL: results_md.py failed"; exit 1; }
for want in 'Commit\*\*: abc1234' '| corridor | 2 | 1.10 ± 0.14 (rev 1.20) | 2.10 ± 0.14 (rev 3.10) |' \
    'fake summary row' 'graph: _Skipped: test._' '_Skipped: no data._' '| defaults | 19 | 114 | 4 | 0 | 11.3 % |' \
    '10.2 %' '| rbpf | 42.0 (41.0 / 42.0 / 43.0) |' '1 min 13 s in all' '^## Recorded earlier'; do
  grep -q -- "$want" "$work/RESULTS.md" || { echo "FAIL: no '$want' in:"; cat "$work/RESULTS.md"; exit 1; }
done
if out=$(python3 "$py" "$work" --commit x --date y 2>&1); then echo "FAIL: accepted a folder without parts.txt"; exit 1; fi
echo "$out" | grep -q "no $work/parts.txt: not an output folder of results.sh" || { echo "FAIL: unclear error: $out"; exit 1; }
echo ok
