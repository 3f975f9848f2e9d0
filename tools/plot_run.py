#!/usr/bin/python3
"""Plots of a turbid flow run folder: front position against time (front.png) and the
span-averaged side view of the tracked scalar at the end (side_view.png).

Usage: /usr/bin/python3 tools/plot_run.py RUN_DIR
Needs python3-matplotlib (installed by scripts/setup.sh)."""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_timeseries(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def main(run):
    ts = read_timeseries(os.path.join(run, "timeseries.csv"))
    summary = json.load(open(os.path.join(run, "summary.json")))
    if ts and "front_position" in summary:
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(ts["time"], ts["front_position"], "k-", label="turbid")
        speed, gp = summary.get("front_speed"), summary.get("reduced_gravity")
        t = ts["time"]
        x0 = ts["front_position"][0]
        if speed is not None and not math.isnan(speed):
            ax.plot(t, [x0 + speed * ti for ti in t], "b--", lw=0.8,
                    label=f"fit: U_f = {speed:.4g} m/s, Fr_H = {summary['front_froude']:.3f}")
        if gp:
            cfg_h = None
            try:
                import tomllib
                cfg = tomllib.load(open(os.path.join(run, "config.resolved.toml"), "rb"))
                cfg_h = cfg["domain"]["length"][1]
            except Exception:
                pass
            if cfg_h:
                ub = 0.5 * math.sqrt(gp * cfg_h)
                ax.plot(t, [x0 + ub * ti for ti in t], "r:", lw=0.8, label="Benjamin (1968): Fr_H = 1/2")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("front position [m]")
        ax.set_title(summary.get("case", ""))
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(run, "front.png"), dpi=120)
        plt.close(fig)
    sv = os.path.join(run, "side_view.csv")
    if os.path.exists(sv):
        with open(sv) as f:
            lines = [ln for ln in f if not ln.startswith("#")]
        xs = [float(v) for v in lines[0].split(",")]
        ys = [float(v) for v in lines[1].split(",")]
        c = [[float(v) for v in ln.split(",")] for ln in lines[2:]]
        fig, ax = plt.subplots(figsize=(8, 2.8))
        m = ax.pcolormesh(xs, ys, c, shading="nearest", cmap="viridis")
        fig.colorbar(m, ax=ax, label="span-averaged concentration")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title(f"{summary.get('case', '')}, t = {summary.get('time', 0):.3g} s")
        fig.tight_layout()
        fig.savefig(os.path.join(run, "side_view.png"), dpi=120)
        plt.close(fig)
    print(f"plots written to {run}")


if __name__ == "__main__":
    main(sys.argv[1])
