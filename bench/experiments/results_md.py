#!/usr/bin/env python3
"""Writes bench/RESULTS.md (to stdout) from the output folder of bench/experiments/results.sh.

Reads OUT/parts.txt (which parts ran, how long, which were skipped), OUT/matrix/<slam>/summary.{md,json}
(paper_matrix.sh), OUT/carmen/<slam>.txt (carmen_seeds.sh's lines), OUT/tracking/<case>.json
(mwf eval-tracking --json), OUT/speed/<slam>/r<k>/metrics.json (mwf run), the peers' figures in
SHARED/data/README.md, and appends the --recorded file verbatim. A part that is absent from parts.txt
or marked skipped there gets a line saying so.
Usage: results_md.py OUT --commit C --date D [--load L] [--seeds N] [--carmen-seeds N] [--shared DIR]
                     [--recorded FILE]
"""
import argparse
import json
import os
import re
import statistics
import sys

# The paper's figures that RESULTS.md compares with (ADNN against the no-people map, its corridor,
# where nothing but the people ahead is not parallel to the robot's motion), and Leigh et al.'s.
PAPER_ADNN_CM = {"1 person": (39.36, 4.98), "2 people": (80.24, 5.90)}  # (filter off, filter on)
LEIGH_FOLLOW_M = "1.33 ± 0.57"
LEG_TRACKER_MOTA = "10.2 %"  # Leigh et al. 2015, Table III, "Moving": joint leg tracker
CARMEN_LOGS = ["intel", "aces", "freiburg-101"]


def fail(msg):
    sys.exit(f"results_md.py: {msg}")


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(f"cannot read {path}: {e}")


def read_parts(out):
    """{name: seconds or 'skipped: why'} from OUT/parts.txt."""
    path = os.path.join(out, "parts.txt")
    if not os.path.exists(path):
        fail(f"no {path}: not an output folder of results.sh")
    parts = {}
    for line in open(path):
        name, _, rest = line.strip().partition(" ")
        if name:
            parts[name] = rest if rest.startswith("skipped") or name.endswith("_load") else int(rest)
    return parts


def machine():
    def first(path, pattern):
        try:
            for line in open(path):
                m = re.match(pattern, line)
                if m:
                    return m.group(1).strip().strip('"')
        except OSError:
            pass
        return "unknown"
    cpu = first("/proc/cpuinfo", r"model name\s*:\s*(.*)")
    mem_kb = first("/proc/meminfo", r"MemTotal:\s*(\d+) kB")
    mem = f"{int(mem_kb) / 1024 / 1024:.1f} GiB" if mem_kb.isdigit() else "unknown"
    os_name = first("/etc/os-release", r"PRETTY_NAME=(.*)")
    return f"{cpu}, {os.cpu_count()} cores, {mem} memory, {os_name}"


def duration(parts, name):
    """How long a part took ("1 min 05 s"), or "skipped" / "not run"."""
    s = parts.get(name)
    if not isinstance(s, int):
        return "not run" if s is None else "skipped"
    return f"{s // 60} min {s % 60:02d} s" if s >= 60 else f"{s} s"


def skipped_line(parts, name):
    """The reason a part did not run, or None when it ran."""
    state = parts.get(name)
    if state is None:
        return f"_Not run (no `{name}` in parts.txt)._"
    if isinstance(state, str):
        return f"_Skipped: {state[len('skipped: '):]}._"
    return None


def cell(row, key, fmt):
    vals = [v for v in row.get(key, []) if v is not None]
    if not vals:
        return "–"
    if len(vals) == 1:
        return fmt.format(vals[0])
    return (fmt + " ± " + fmt).format(statistics.mean(vals), statistics.stdev(vals))


def matrix_section(out, parts, seeds):
    lines = ["## The paper's matrix (Sec. III)", ""]
    runs = {}
    for slam in ("rbpf", "graph"):
        why = skipped_line(parts, f"matrix_{slam}")
        if why:
            lines += [f"{slam}: {why}", ""]
            continue
        runs[slam] = read_json(os.path.join(out, "matrix", slam, "summary.json"))
    lines += [f"Command: `bash bench/experiments/paper_matrix.sh rbpf {seeds} OUT/matrix 2` and the same with "
              f"`graph` (rbpf {duration(parts, 'matrix_rbpf')}, graph {duration(parts, 'matrix_graph')}, 2 runs at a time). "
              f"{seeds} seeds per cell, ADNN in cm (mean ± std) against the no-people run's map (the paper's "
              "ground truth; \"rev\" = estimate → ground truth, which counts ghost points). rbpf with its default "
              "Gaussian proposal; the tracker at its real-data defaults (`core/tracking/README.md`).", ""]
    if runs:
        head = "| world | people |" + "".join(f" {s}, filter on | {s}, filter off |" for s in runs)
        lines += [head, "|---|---|" + "---|---|" * len(runs)]
        for world in ("corridor", "meeting_room"):
            for people in ("1_person", "2_people"):
                row = f"| {world.replace('_', ' ')} | {people.split('_')[0]} |"
                for slam, summary in runs.items():
                    for filt in ("on", "off"):
                        r = summary.get(f"{world}/{people}/filter_{filt}")
                        row += (" – |" if r is None else
                                f" {cell(r, 'adnn_no_people_cm', '{:.2f}')} "
                                f"(rev {cell(r, 'adnn_no_people_reverse_cm', '{:.2f}').split(' ±')[0]}) |")
                lines.append(row)
        lines.append("")
        lines += ["The paper reports, in its corridor (ADNN against the no-people map, filter off → on): "
                  + "; ".join(f"{k} {off:.2f} → {on:.2f} cm" for k, (off, on) in PAPER_ADNN_CM.items())
                  + f"; Leigh et al. report a following distance of {LEIGH_FOLLOW_M} m (set point here 1.0 m). "
                  "Figures of that size show only in a plain corridor with frequent map updates "
                  "(\"Where the paper's corridor result shows\" below).", ""]
    for slam in runs:
        lines += [f"**{slam}**, every column (`OUT/matrix/{slam}/summary.md`):", ""]
        lines += open(os.path.join(out, "matrix", slam, "summary.md")).read().rstrip("\n").split("\n")
        lines.append("")
    return lines


def peers(shared):
    """{log: (odometry ATE, GMapping 'wall / ATE', Cartographer 'wall / ATE')} from the data README."""
    path = os.path.join(shared, "data", "README.md")
    found = {}
    if os.path.exists(path):
        for line in open(path):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) == 4 and cells[0] in CARMEN_LOGS:
                found[cells[0]] = tuple(cells[1:])
    return found


def ate_wall(wall_slash_ate):
    """The data README's "41.0 / 0.144" (wall s / ATE m) as "0.144, 41.0 s"."""
    if "/" not in wall_slash_ate:
        return wall_slash_ate
    wall, ate = (x.strip() for x in wall_slash_ate.split("/"))
    return f"{ate}, {wall} s"


def carmen_section(out, parts, seeds, shared):
    lines = ["## Real data: the CARMEN logs", ""]
    why = skipped_line(parts, "carmen_rbpf") if "carmen" not in parts else skipped_line(parts, "carmen")
    if why:
        return lines + [why, ""]
    lines += [f"Command: `bash bench/experiments/carmen_seeds.sh SLAM {seeds} bench/carmen_slam/carmen_SLAM.yaml "
              "OUT/carmen/SLAM` for rbpf and graph: each log of `../shared/data/carmen` degraded once by the shared "
              f"protocol (`carmen_degrade.py`, seed 1), run with filter seeds 1–{seeds} at 0.05 m, scored by "
              "`ate.py`. ATE in m, min–max over the seeds, and the mean wall time of a run (2 runs at a time; "
              f"the part took rbpf {duration(parts, 'carmen_rbpf')}, graph {duration(parts, 'carmen_graph')}). "
              "The peers' figures are those of `../shared/data/README.md` (real OpenSLAM GMapping and "
              "Cartographer on the same degraded logs, seed 1, 5 cm maps).", ""]
    results = {}
    for slam in ("rbpf", "graph"):
        if not isinstance(parts.get(f"carmen_{slam}"), int):
            continue
        path = os.path.join(out, "carmen", f"{slam}.txt")
        results[slam] = {}
        for line in open(path):
            m = re.match(r"(\S+): ATE m per seed ([0-9. ]+) \| min ([0-9.]+) max ([0-9.]+) \| mean wall ([0-9.]+) s",
                         line)
            if m:
                results[slam][m.group(1)] = (m.group(2).split(), m.group(3), m.group(4), m.group(5))
        if not results[slam]:
            fail(f"{path} holds no line of carmen_seeds.sh")
    ref = peers(shared)
    head = "| log |" + "".join(f" {s}: ATE min–max, wall |" for s in results)
    head += " OpenSLAM GMapping: ATE, wall | Cartographer: ATE, wall | odometry alone |"
    lines += [head, "|---|" + "---|" * (len(results) + 3)]
    for log in CARMEN_LOGS:
        row = f"| {log} |"
        for slam in results:
            r = results[slam].get(log)
            if r is None:
                row += " – |"
            else:  # the graph back end draws no random numbers: the same ATE at every seed
                row += f" {r[1]} (every seed), {r[3]} s |" if r[1] == r[2] else f" {r[1]}–{r[2]}, {r[3]} s |"
        odo, gm, ca = ref.get(log, ("–", "–", "–"))
        row += f" {ate_wall(gm)} | {ate_wall(ca)} | {odo} |"
        lines.append(row)
    lines += ["", "ATE per seed (m):", ""]
    lines += ["| log | back end | " + " | ".join(f"s{k}" for k in range(1, seeds + 1)) + " |",
              "|---|---|" + "---|" * seeds]
    for log in CARMEN_LOGS:
        for slam in results:
            r = results[slam].get(log)
            if r:
                lines.append(f"| {log} | {slam} | " + " | ".join(r[0]) + " |")
    if "carmen_graph" not in parts:
        lines += ["", "The graph back end was not run on these logs (`CARMEN_GRAPH=0`)."]
    return lines + [""]


def tracking_section(out, parts):
    lines = ["## People tracking: leg_tracker's moving-robot benchmark", ""]
    why = skipped_line(parts, "tracking")
    if why:
        return lines + [why, ""]
    lines += ["Command: `mwf eval-tracking general_tracking_moving_1.bag --scan-topic /scan --odom-topic /odom "
              "--truth-topic /ground_truth_people_tracks --min-angle-deg -80 --max-angle-deg 12 --json …` "
              "(the bag extracted from `../shared/data/leg_tracker_benchmarks/general_tracking_moving_1.bag.zip`; "
              "`--config worlds/params/tracker_paper.yaml` for the paper's rules), scored by the rules of the "
              "benchmark's clear_mot.py (`bench/eval_tracking/README.md`).", "",
              "| | matched | misses | false positives | ID switches | MOTA |", "|---|---|---|---|---|---|"]
    for case, label in (("paper_rules", "paper rules (`worlds/params/tracker_paper.yaml`)"), ("defaults", "defaults")):
        m = read_json(os.path.join(out, "tracking", f"{case}.json"))
        lines.append(f"| {label} | {m['matches']} | {m['misses']} | {m['false_positives']} | {m['id_switches']} | "
                     f"{100 * m['mota']:.1f} % |")
    lines.append(f"| leg_tracker (Leigh et al. 2015, Table III) | | | | | {LEG_TRACKER_MOTA} |")
    return lines + [""]


def speed_section(out, parts):
    lines = ["## Whole-run speed", ""]
    lines += ["Command: `taskset -c 0 mwf run worlds/scenarios/corridor_2_people.yaml --slam SLAM --seed 1 --no-bag "
              "--no-images --out OUT/speed/SLAM/rK`, three runs one after the other on one core; "
              "`timing.*` of `metrics.json`, median of the three (all three in brackets). Wall-clock figures "
              "depend on the machine and on what else runs on it (±30 % on the project's 2-core VM); the load average "
              f"(1 / 5 / 15 min) just before these runs was {parts.get('speed_load', 'not recorded')}.", "",
              "| back end | real-time factor (×) | mean processed update (ms) | peak resident memory (MB) |",
              "|---|---|---|---|"]
    for slam in ("rbpf", "graph"):
        why = skipped_line(parts, f"speed_{slam}")
        if why:
            lines.append(f"| {slam} | {why} | | |")
            continue
        t = [read_json(os.path.join(out, "speed", slam, f"r{k}", "metrics.json"))["timing"] for k in (1, 2, 3)]
        def med(key, fmt):
            v = [x[key] for x in t]
            return f"{fmt.format(statistics.median(v))} ({' / '.join(fmt.format(x) for x in v)})"
        lines.append(f"| {slam} | {med('real_time_factor', '{:.1f}')} | {med('slam_mean_processed_update_ms', '{:.1f}')} | "
                     f"{med('peak_resident_mb', '{:.0f}')} |")
    return lines + [""]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("--commit", required=True)
    ap.add_argument("--date", required=True)
    ap.add_argument("--load", default="unknown")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--carmen-seeds", type=int, help="default: --seeds")
    ap.add_argument("--shared", default="../shared")
    ap.add_argument("--recorded")
    a = ap.parse_args()
    a.carmen_seeds = a.carmen_seeds or a.seeds
    parts = read_parts(a.out)
    lines = ["# mwf — measured results", "",
             "Generated by `bench/experiments/results.sh` — do not edit: change the script, "
             "`bench/experiments/results_md.py` or `bench/experiments/recorded_results.md`, and rerun it.", "",
             f"- **Date**: {a.date}",
             f"- **Commit**: {a.commit}",
             f"- **Machine**: {machine()}; load average at the start {a.load}",
             f"- **Command**: `bash bench/experiments/results.sh {a.out} {a.seeds}`"
             + (f" with `CARMEN_SEEDS={a.carmen_seeds}`" if a.carmen_seeds != a.seeds else "")
             + f", {duration(parts, 'total')} in all. Map and tracking figures do not depend on the machine "
             "(runs are deterministic bit for bit, `tests/README.md`); speed figures are wall-clock.",
             "- Blocks measured by hand earlier, each with its own date and command, follow the generated "
             "sections (\"Recorded earlier\").", ""]
    lines += matrix_section(a.out, parts, a.seeds)
    lines += carmen_section(a.out, parts, a.carmen_seeds, a.shared)
    lines += tracking_section(a.out, parts)
    lines += speed_section(a.out, parts)
    print("\n".join(lines))
    if a.recorded:
        try:
            print(open(a.recorded).read().rstrip("\n"))
        except OSError as e:
            fail(f"cannot read {a.recorded}: {e}")


if __name__ == "__main__":
    main()
