#!/usr/bin/python3
"""Figures of the paper-channel study (seed-paper Part 1, Fig. 3-7) from the run folders that
cases/paper_channel/run_study.sh leaves in STUDY_DIR (none, d005, ..., d100):

  fig3_profiles.png       u/U and c/C against y/h at the profile stations (Ellison-Turner U, h, C),
                          with the measured profiles of cases/paper_channel/data/experimental_profiles.csv
  fig4_front.png          head position against time, all runs
  fig5_side_views.png     span-averaged c/c_in at t = 20 s, all runs
  fig6_suspended_load.png Q_s(x) / (u0 h c_in) at 40 s and at the end, all runs
  fig7_deposits.png       deposit mass per bed area at 40 s and at the end, all runs
  study_summary.csv       per run: diameter, w_s, final head position, head position at 60 s,
                          time the head reaches x = 4 m, head speed over 2-20 s and
                          the last 20 s, fractions of the inflow deposited and passed out
                          through the outlet, budget error

usage: paper_channel_figures.py STUDY_DIR
"""
import csv
import glob
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RUNS = ["none", "d005", "d012", "d020", "d030", "d040", "d050", "d100"]
LABEL = {"none": "no particles", "d005": "5 um", "d012": "12 um", "d020": "20 um", "d030": "30 um",
         "d040": "40 um", "d050": "50 um", "d100": "100 um"}
U0, H_IN = 0.11, 0.03


def read_csv(path):
    with open(path) as f:
        rows = [r for r in f if not r.startswith("#")]
    rd = csv.DictReader(rows)
    cols = {k: [] for k in rd.fieldnames}
    for r in rd:
        for k, v in r.items():
            cols[k].append(float(v))
    return cols


def read_grid_csv(path):
    with open(path) as f:
        rows = [r.strip() for r in f if not r.startswith("#")]
    x = [float(v) for v in rows[0].split(",")]
    y = [float(v) for v in rows[1].split(",")]
    z = [[float(v) for v in r.split(",")] for r in rows[2:]]
    return x, y, z


EXP_DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cases", "paper_channel", "data",
                        "experimental_profiles.csv")


def read_experimental(path=EXP_DATA):
    """Measured profiles (see the file's header for the sources): {(source, run): {quantity: [(y, v)]}}."""
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        rows = [r for r in f if not r.startswith("#")]
    runs = {}
    for r in csv.DictReader(rows):
        q = runs.setdefault((r["source"], r["run"]), {}).setdefault(r["quantity"], [])
        q.append((float(r["y_cm"]), float(r["value"])))
    for qs in runs.values():
        for pts in qs.values():
            pts.sort()
    return runs


def interp(pts, y):
    """Piecewise-linear through (y, v) points, held constant beyond the first and last."""
    if y <= pts[0][0]:
        return pts[0][1]
    for (y0, v0), (y1, v1) in zip(pts, pts[1:]):
        if y <= y1:
            return v0 + (v1 - v0) * (y - y0) / (y1 - y0)
    return pts[-1][1]


def ellison_turner(qs, n=4000):
    """U, h, C of one measured run, as the solver forms them (docs/sediment.md): U h = int u dy,
    U^2 h = int u^2 dy, U C h = int u c dy. u is piecewise linear through the points with u = 0
    at the bed (no slip), integrated up to the first point with u <= 0 or else the highest
    point (no extrapolation above the measurements); c is piecewise linear, held constant
    below its lowest and above its highest point. C is None without a concentration profile."""
    u = [(0.0, 0.0)] + [p for p in qs["u_cm_s"] if p[0] > 0]
    top = next((y for y, v in u[1:] if v <= 0), u[-1][0])
    c = qs.get("c_vol")
    uh = u2h = uch = 0.0
    prev = None
    for k in range(n + 1):
        y = top * k / n
        uy = max(interp(u, y), 0.0)
        cur = (uy, uy * uy, uy * interp(c, y) if c else 0.0)
        if prev:
            dy = top / n
            uh += 0.5 * dy * (prev[0] + cur[0]); u2h += 0.5 * dy * (prev[1] + cur[1])
            uch += 0.5 * dy * (prev[2] + cur[2])
        prev = cur
    return u2h / uh, uh * uh / u2h, (uch / uh if c else None)


def sample(run_dir, kind, tag):
    p = os.path.join(run_dir, "samples", "%s_%s.csv" % (kind, tag))
    return p if os.path.exists(p) else None


def tag_of(t):
    return "t%09.3f" % t


def inlet_c(run_dir):
    """Inflow value of the study's scalar "sed" on the inlet patch, given as `scalars = { sed = c }`
    or as `excess_density = { sed = e }` (c = e / excess_density_ratio)."""
    import tomllib
    with open(os.path.join(run_dir, "config.resolved.toml"), "rb") as f:
        cfg = tomllib.load(f)
    sed = next(s for s in cfg["scalars"] if s["name"] == "sed")
    for patch in cfg["boundary"]["x_lo"].get("patch", []):
        if patch.get("type") != "inflow":
            continue
        if "sed" in patch.get("excess_density", {}):
            return patch["excess_density"]["sed"] / sed["excess_density_ratio"]
        return patch.get("scalars", {}).get("sed", 0.0)
    sys.exit("no inflow patch on x_lo in " + run_dir)


def speed(t, x, t0, t1):
    pts = [(a, b) for a, b in zip(t, x) if t0 <= a <= t1]
    if len(pts) < 3:
        return float("nan")
    n = len(pts)
    st = sum(p[0] for p in pts); sx = sum(p[1] for p in pts)
    stt = sum(p[0] ** 2 for p in pts); stx = sum(p[0] * p[1] for p in pts)
    return (n * stx - st * sx) / (n * stt - st * st)


def value_at(t, x, t0):
    """x(t0) by linear interpolation (nan outside the series)."""
    for (ta, xa), (tb, xb) in zip(zip(t, x), zip(t[1:], x[1:])):
        if ta <= t0 <= tb:
            return xa + (xb - xa) * (t0 - ta) / (tb - ta) if tb > ta else xa
    return float("nan")


def first_time(t, x, level):
    """First time x reaches level (nan if never)."""
    for a, b in zip(t, x):
        if b >= level:
            return a
    return float("nan")


def main(study):
    runs = [r for r in RUNS if os.path.exists(os.path.join(study, r, "summary.json"))]
    if not runs:
        sys.exit("no finished runs in " + study)
    summ = {r: json.load(open(os.path.join(study, r, "summary.json"))) for r in runs}
    ts = {r: read_csv(os.path.join(study, r, "timeseries.csv")) for r in runs}
    cin = inlet_c(os.path.join(study, runs[0]))
    t_end = max(summ[r]["time"] for r in runs)

    def end_label(r):
        """The run's label, with its end time where it ended before the others (an end-time panel)."""
        return LABEL[r] + ("" if summ[r]["time"] > t_end - 1.0 else " (t = %.4g s)" % summ[r]["time"])

    # Fig. 4: head position
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for r in runs:
        ax.plot(ts[r]["time"], ts[r]["front_position"], label=LABEL[r])
    ax.set_xlabel("t [s]"); ax.set_ylabel("head position x_f [m]"); ax.set_ylim(0, 4.29)
    ax.set_title("Head position (Fig. 4): depth average > 2 % of c_in")
    ax.legend(fontsize=8); ax.grid(alpha=0.3)
    fig.tight_layout(); fig.savefig(os.path.join(study, "fig4_front.png"), dpi=130); plt.close(fig)

    # Fig. 5: side views at 20 s (or at the end of a run stopped before)
    side = {r: sample(os.path.join(study, r), "side", tag_of(20.0)) or sample(os.path.join(study, r), "side", "final")
            for r in runs}
    shown = [r for r in runs if side[r]]
    if shown:
        fig, axes = plt.subplots(len(shown), 1, figsize=(9, 1.1 * len(shown) + 0.6), sharex=True, squeeze=False)
        axes = [a[0] for a in axes]
        for ax, r in zip(axes, shown):
            x, y, c = read_grid_csv(side[r])
            im = ax.pcolormesh(x, y, [[v / cin for v in row] for row in c], vmin=0, vmax=1, cmap="viridis",
                               shading="nearest")
            ax.set_ylim(0, 0.12); ax.set_ylabel("y [m]", fontsize=7)
            ax.text(0.01, 0.75, LABEL[r], transform=ax.transAxes, color="w", fontsize=8)
        axes[-1].set_xlabel("x [m]")
        fig.subplots_adjust(bottom=0.12 if len(shown) < 4 else 0.06, top=0.92)
        fig.colorbar(im, ax=axes, label="c / c_in", shrink=0.6)
        fig.suptitle("Side views at t = 20 s (Fig. 5), span averaged")
        fig.savefig(os.path.join(study, "fig5_side_views.png"), dpi=130); plt.close(fig)

    # Fig. 6: suspended load
    q0 = U0 * H_IN * cin
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, tag, title in ((axes[0], tag_of(40.0), "t = 40 s"), (axes[1], "final", "t = %g s" % t_end)):
        for r in runs:
            p = sample(os.path.join(study, r), "channel", tag)
            if p:
                d = read_csv(p)
                ax.plot(d["x"], [v / q0 for v in d["qs_total"]], label=end_label(r) if tag == "final" else LABEL[r])
        ax.set_xlabel("x [m]"); ax.set_title("Q_s(x) (eq. 9), " + title); ax.grid(alpha=0.3)
    axes[0].set_ylabel("Q_s / (u0 h c_in)"); 
    for ax in axes:
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    fig.tight_layout(); fig.savefig(os.path.join(study, "fig6_suspended_load.png"), dpi=130); plt.close(fig)

    # Fig. 7: deposit maps
    settl = [r for r in runs if r != "none"]
    if settl:
        height = 0.9 * len(settl) + 1.8  # inches: rows of 0.9, room for the titles and x labels
        fig, axes = plt.subplots(len(settl), 2, figsize=(11, height), sharex=True, squeeze=False)
        fig.subplots_adjust(top=1.0 - 0.8 / height, bottom=0.6 / height)
        vmax = 0.0
        maps = {}
        for r in settl:
            for col, tag in enumerate((tag_of(40.0), "final")):
                p = sample(os.path.join(study, r), "deposit", tag)
                if not p:
                    continue
                d = read_csv(p)
                xs = sorted(set(d["x"])); zs = sorted(set(d["z"]))
                nx = len(xs)
                grid = [d["deposit_total"][k * nx:(k + 1) * nx] for k in range(len(zs))]
                maps[(r, col)] = (xs, zs, grid)
                vmax = max(vmax, max(max(g) for g in grid))
        for row, r in enumerate(settl):
            for col in range(2):
                ax = axes[row][col]
                if (r, col) in maps:
                    xs, zs, grid = maps[(r, col)]
                    # log scale over four decades: the 100 um deposit near the inlet is ~1e3x the
                    # thin 5 um one, which a linear scale shows as uniform
                    top = vmax or 1.0
                    norm = matplotlib.colors.LogNorm(vmin=top * 1e-4, vmax=top)
                    floor = [[max(v, top * 1e-4) for v in row_] for row_ in grid]
                    im = ax.pcolormesh(xs, zs, floor, norm=norm, cmap="copper_r", shading="nearest")
                ax.set_yticks([])
                label = end_label(r) if col else LABEL[r]
                if (r, col) not in maps:
                    label = LABEL[r] + ": no sample (the run stopped at %.4g s)" % summ[r]["time"]
                ax.text(0.01, 0.6, label, transform=ax.transAxes, fontsize=7)
        axes[0][0].set_title("deposit at t = 40 s"); axes[0][1].set_title("deposit at t = %g s" % t_end)
        axes[-1][0].set_xlabel("x [m]"); axes[-1][1].set_xlabel("x [m]")
        fig.colorbar(im, ax=axes, label="kg/m2 (log scale;\nbelow 1e-4 of the maximum: lightest)",
                     shrink=0.6 if len(settl) > 3 else 0.9)
        fig.suptitle("Bed deposit (Fig. 7), plan view, z across", y=1.0 - 0.2 / height)
        fig.savefig(os.path.join(study, "fig7_deposits.png"), dpi=130); plt.close(fig)

    # Fig. 3: dimensionless profiles (12 um if present)
    ref = "d012" if "d012" in runs else runs[0]
    rd = os.path.join(study, ref)
    pp, cp = sample(rd, "profiles", "final"), sample(rd, "channel", "final")
    if pp and cp:
        prof, chan = read_csv(pp), read_csv(cp)
        dx = chan["x"][1] - chan["x"][0]
        fig, axes = plt.subplots(1, 2, figsize=(8, 4.5), sharey=True)
        for key in prof:
            if not key.startswith("u@"):
                continue
            xs = float(key[2:]); i = min(int(xs / dx), len(chan["x"]) - 1)
            U, h, C = chan["U"][i], chan["h"][i], chan["C"][i]
            if not all(math.isfinite(v) and v > 0 for v in (U, h, C)):
                continue
            yh = [y / h for y in prof["y"]]
            axes[0].plot([u / U for u in prof[key]], yh, label="x = %g m" % xs)
            axes[1].plot([c / C for c in prof["c@" + key[2:]]], yh, label="x = %g m" % xs)
        marks = {"DAPER1": "o", "DAPER2": "s", "TK1309-400": "^", "TK1309-800": "v"}
        exp_label = {"Garcia1993": "Garcia (1993) %s, 9 um, S = 0.08",
                     "Altinakar1988": "Altinakar (1988) %s, 14 um, S = 0.01"}
        for (src, run), qs in sorted(read_experimental().items()):
            U, h, C = ellison_turner(qs)
            print("measured %s %s: U = %.3g cm/s, h = %.3g cm, C = %s" % (src, run, U, h, "%.3g" % C if C else "-"))
            lab = exp_label.get(src, src + " %s") % run
            style = dict(marker=marks.get(run, "o"), facecolors="none", edgecolors="k", s=22, linewidths=0.8)
            axes[0].scatter([v / U for _, v in qs["u_cm_s"]], [y / h for y, _ in qs["u_cm_s"]], label=lab, **style)
            if C and "c_vol" in qs:
                axes[1].scatter([v / C for _, v in qs["c_vol"]], [y / h for y, _ in qs["c_vol"]], label=lab, **style)
        axes[0].set_xlabel("u / U"); axes[1].set_xlabel("c / C"); axes[0].set_ylabel("y / h")
        for ax in axes:
            ax.set_ylim(0, 3); ax.grid(alpha=0.3); ax.legend(fontsize=6)
        fig.suptitle("%s, t = %g s: profiles normalised by Ellison-Turner U, h, C (Fig. 3)\n"
                     "lines: this run; symbols: measured (cases/paper_channel/data/experimental_profiles.csv), "
                     "not the Garcia & Parker 1993 data" % (LABEL[ref], summ[ref]["time"]), fontsize=8)
        fig.tight_layout(); fig.savefig(os.path.join(study, "fig3_profiles.png"), dpi=130); plt.close(fig)

    # Summary table
    with open(os.path.join(study, "study_summary.csv"), "w") as f:
        f.write("run,diameter_um,settling_velocity_m_s,front_final_m,front_60s_m,t_front_4m_s,speed_2_20s_m_s,"
                "speed_last20s_m_s,deposited_fraction,outflow_fraction,budget_error\n")
        for r in runs:
            s = summ[r]
            b = s["scalar_budget"]["sed"]
            t, x = ts[r]["time"], ts[r]["front_position"]
            f.write("%s,%g,%.4g,%.4f,%.4f,%.1f,%.4f,%.4f,%.4f,%.4f,%.2e\n" % (
                # (the particle-free run keeps its grain but does not settle: diameter 0 here)
                r, b["diameter"] * 1e6 if b["settling_velocity"] > 0 else 0.0, b["settling_velocity"],
                s["front_position"], value_at(t, x, 60.0),
                first_time(t, x, 4.0), speed(t, x, 2.0, 20.0),
                speed(t, x, s["time"] - 20.0, s["time"]), b["bed"] / max(b["inflow"], 1e-300),
                b["outflow"] / max(b["inflow"], 1e-300), s["sediment_budget_relative_error"]))
    print(open(os.path.join(study, "study_summary.csv")).read())
    print("figures in", study, ":", " ".join(sorted(os.path.basename(p) for p in glob.glob(os.path.join(study, "fig*.png")))))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
