#!/usr/bin/python3
"""The head table of a paper-channel study (cases/paper_channel/README.md), as Markdown: for each
run folder in STUDY_DIR (none, d005, ..., d100; those that exist) the head speed (least-squares
line through the head positions over 2-20 s and 20-50 s), the head at 20 / 30 / 40 / 50 s and how
far it is behind the reference run's head then (per cent of the reference's), when the head first
reaches x = 4 m and the outlet, and the shares of what entered by then that lie on the bed and
have left through the outlet at a common time T, with each run's end time and sediment budget
error at its end.

A run that stops earlier than a time shows "-" there. The reference is the particle-free run
("none") unless named. T is --at T, else the earliest end of the runs; a run that ends before
T gives its shares at its end, and says when.

usage: paper_channel_heads.py STUDY_DIR [REFERENCE_RUN] [--at T]
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paper_channel_figures import LABEL, RUNS, first_time, read_csv, speed, value_at  # noqa: E402

TIMES = (20.0, 30.0, 40.0, 50.0)
OUTLET = 4.29  # the channel's length: the head position where the current reaches the outlet


def fmt(v, spec):
    return spec % v if math.isfinite(v) else "-"


def heads(run_dir, t_at):
    ts = read_csv(os.path.join(run_dir, "timeseries.csv"))
    summary = json.load(open(os.path.join(run_dir, "summary.json")))
    t, x = ts["time"], ts["front_position"]
    t_share = min(t_at, t[-1])
    return {
        "end": summary["time"], "budget": summary["sediment_budget_relative_error"],
        "speed": [speed(t, x, 2.0, 20.0), speed(t, x, 20.0, 50.0) if t[-1] >= 50.0 else float("nan")],
        "head": [value_at(t, x, s) for s in TIMES],
        "reach": [first_time(t, x, 4.0), first_time(t, x, OUTLET - 1e-9)],
        "bed": value_at(t, ts["bed_sed"], t_share) / value_at(t, ts["inflow_sed"], t_share),
        "out": value_at(t, ts["outflow_sed"], t_share) / value_at(t, ts["inflow_sed"], t_share),
        "share_time": t_share,
    }


def table(study, ref, t_share=None):
    runs = [r for r in RUNS if os.path.exists(os.path.join(study, r, "summary.json"))]
    if ref not in runs:
        sys.exit("no finished reference run %s in %s" % (ref, study))
    if t_share is None:
        t_share = min(json.load(open(os.path.join(study, r, "summary.json")))["time"] for r in runs)
    h = {r: heads(os.path.join(study, r), t_share) for r in runs}
    lines = ["| run | to t [s] | head speed 2-20 / 20-50 s [m/s] | head at 20 / 30 / 40 / 50 s [m] | "
             "behind %s at 20 / 30 / 40 / 50 s | x = 4 m / outlet at [s] | on the bed / out at %g s | "
             "budget error |" % (LABEL[ref], t_share),
             "|---|---|---|---|---|---|---|---|"]
    for r in runs:
        d = h[r]
        behind = [100.0 * (1.0 - a / b) for a, b in zip(d["head"], h[ref]["head"])]
        lines.append("| %s | %.1f | %s / %s | %s | %s | %s / %s | %.1f / %.1f %%%s | %.1e |" % (
            LABEL[r], d["end"], fmt(d["speed"][0], "%.4f"), fmt(d["speed"][1], "%.4f"),
            " / ".join(fmt(v, "%.3f") for v in d["head"]),
            "-" if r == ref else " / ".join(fmt(v, "%.1f %%") for v in behind),
            fmt(d["reach"][0], "%.1f"), fmt(d["reach"][1], "%.1f"), 100.0 * d["bed"], 100.0 * d["out"],
            "" if d["share_time"] > t_share - 1e-6 else " (at %.1f s)" % d["share_time"], d["budget"]))
    return "\n".join(lines)


if __name__ == "__main__":
    args = sys.argv[1:]
    at = None
    if "--at" in args:
        i = args.index("--at")
        if i + 1 >= len(args):
            sys.exit(__doc__)
        at = float(args[i + 1])
        del args[i:i + 2]
    if len(args) not in (1, 2):
        sys.exit(__doc__)
    print(table(args[0], args[1] if len(args) == 2 else "none", at))
