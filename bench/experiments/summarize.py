#!/usr/bin/env python3
"""Summarises a paper_matrix.sh output folder: one row per (world, people, filter) over seeds.

Reads every */metrics.json below the folder; prints a Markdown table (mean ± std over seeds) of
ADNN against the no-people map (the paper's metric, cm), its reverse direction, ADNN against the
exact geometry, the trajectory's ATE (which sees a map stretched along a featureless corridor; the
ADNN from ground truth to estimate does not), filter precision/recall, MOTA, following distance,
collisions, wrong-person switches, route completion and real-time factor; writes summary.json
beside it.
Usage: summarize.py FOLDER
"""
import json
import os
import sys

from table_format import ms




def main(folder):
    rows = {}
    for dirpath, _, files in sorted(os.walk(folder)):
        if "metrics.json" not in files:
            continue
        with open(os.path.join(dirpath, "metrics.json")) as f:
            m = json.load(f)
        world = os.path.basename(os.path.dirname(dirpath))
        case = os.path.basename(dirpath)
        people = case.split("-")[0]
        key = (world, people, "filter_off" not in case)
        rows.setdefault(key, []).append(m)
    out = {}
    print("| world | people | filter | runs | ADNN vs no-people (cm) | reverse (cm) | ADNN vs geometry (cm) | ATE (m) | "
          "filter P | filter R | MOTA | follow dist (m) | collisions | wrong switches | route done | RT factor |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for (world, people, filt), ms_ in sorted(rows.items()):
        g = lambda k, sub: [r.get(k, {}).get(sub) for r in ms_]
        fol = [r["following"] for r in ms_]
        row = {
            "runs": len(ms_),
            "adnn_no_people_cm": g("adnn_no_people", "adnn_cm"),
            "adnn_no_people_reverse_cm": g("adnn_no_people", "adnn_reverse_cm"),
            "adnn_exact_cm": g("adnn_exact", "adnn_cm"),
            "ate_m": g("trajectory", "ate_rmse_m"),
            "filter_precision": g("filter", "precision"),
            "filter_recall": g("filter", "recall"),
            "mota": g("tracking", "mota"),
            "follow_distance_m": [f["target_distance_m"]["mean"] if f["follower"] else None for f in fol],
            "collisions": [f["collisions_static"] + f["collisions_people"] for f in fol],
            "wrong_switches": [f["wrong_person_switches"] for f in fol],
            "route_completed": [f["route_completed"] for f in fol],
            "real_time_factor": g("timing", "real_time_factor"),
        }
        out["/".join([world, people, "filter_on" if filt else "filter_off"])] = row
        print("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {}/{} | {} |".format(
            world, people, "on" if filt else "off", len(ms_), ms(row["adnn_no_people_cm"]),
            ms(row["adnn_no_people_reverse_cm"]), ms(row["adnn_exact_cm"]), ms(row["ate_m"], "{:.3f}"),
            ms(row["filter_precision"], "{:.3f}"),
            ms(row["filter_recall"], "{:.3f}"), ms(row["mota"], "{:.3f}"), ms(row["follow_distance_m"]),
            sum(row["collisions"]), sum(row["wrong_switches"]), sum(1 for x in row["route_completed"] if x),
            len(ms_), ms(row["real_time_factor"], "{:.1f}")))
    with open(os.path.join(folder, "summary.json"), "w") as f:
        json.dump(out, f, indent=1)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
