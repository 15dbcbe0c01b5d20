#!/usr/bin/env python3
"""Summarises a sweep.sh output folder: one row per value of the swept parameter, over seeds.

Reads every <VALUE>-s<SEED>/metrics.json below the folder; prints a Markdown table (mean ± std over
seeds) of people-filter precision and recall (overall and for beams within 3 m), tracking MOTA,
ADNN against the exact geometry (cm) and its reverse direction (which counts ghost points), ATE,
following distance and completed routes; writes summary.json beside it. Values sort numerically
when they all are numbers.
Usage: sweep_summary.py FOLDER KEY
"""
import json
import os
import re
import sys

from table_format import ms




def near_recall(m):
    bands = m.get("filter", {}).get("by_range") or []
    return bands[0].get("recall") if bands else None


def main(folder, key):
    runs = {}
    for name in sorted(os.listdir(folder)):
        match = re.fullmatch(r"(.+)-s(\d+)", name)
        path = os.path.join(folder, name, "metrics.json")
        if not match or not os.path.isfile(path):
            continue
        with open(path) as f:
            runs.setdefault(match.group(1), []).append(json.load(f))
    def order(v):
        try:
            return (0, float(v), v)
        except ValueError:
            return (1, 0.0, v)
    out = {}
    print("| {} | runs | filter P | filter R | R within 3 m | MOTA | ADNN vs geometry (cm) | reverse (cm) | ATE (m) | "
          "follow dist (m) | route done |".format(key))
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for value in sorted(runs, key=order):
        ms_ = runs[value]
        g = lambda k, sub: [r.get(k, {}).get(sub) for r in ms_]
        fol = [r.get("following", {}) for r in ms_]
        row = {
            "runs": len(ms_),
            "filter_precision": g("filter", "precision"),
            "filter_recall": g("filter", "recall"),
            "filter_recall_0_3m": [near_recall(r) for r in ms_],
            "mota": g("tracking", "mota"),
            "adnn_exact_cm": g("adnn_exact", "adnn_cm"),
            "adnn_exact_reverse_cm": g("adnn_exact", "adnn_reverse_cm"),
            "ate_rmse_m": g("trajectory", "ate_rmse_m"),
            # No distance when the robot never followed (no target found): "–", not 0.
            "follow_distance_m": [f["target_distance_m"]["mean"] if f.get("follower") and f["target_distance_m"]["n"]
                                  else None for f in fol],
            "route_completed": [f.get("route_completed") for f in fol],
        }
        out[value] = row
        print("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {}/{} |".format(
            value, len(ms_), ms(row["filter_precision"], "{:.3f}"), ms(row["filter_recall"], "{:.3f}"),
            ms(row["filter_recall_0_3m"], "{:.3f}"), ms(row["mota"], "{:.3f}"), ms(row["adnn_exact_cm"]),
            ms(row["adnn_exact_reverse_cm"]), ms(row["ate_rmse_m"], "{:.3f}"), ms(row["follow_distance_m"]),
            sum(1 for x in row["route_completed"] if x), len(ms_)))
    with open(os.path.join(folder, "summary.json"), "w") as f:
        json.dump({"key": key, "values": out}, f, indent=1)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
