"""Hybrid channel: the seed paper's Fig. 13-15 and the sediment budget from one run folder, or
the table of the cut study (run_study.sh) from a study folder.

  /usr/bin/python3 cases/hybrid_channel/figures.py RUN [--ee EE_RUN] [--check]
  /usr/bin/python3 cases/hybrid_channel/figures.py --study STUDY_DIR

RUN: prints the head position at 10, 20, 30 s, the deposited mass and its mean distance from the
inlet per size group (the Eulerian classes and the particle bins), the fines' and the particles'
shares of Q_s, the largest bed thickness and the closure of the whole sediment budget; writes
RUN/fig13_side_views.png (at the sample times: (a) the fine concentration, span-averaged,
(b) the particles coloured by age, (c) the particles drawn by size), RUN/fig14_deposit.png
(deposit per size group against distance), RUN/fig15_coarse_deposit.png (with --ee: the deposit
of the particles >= 100 um against the bed of the Eulerian 100 um run EE_RUN of
cases/paper_channel, each per unit length over its own total), RUN/budget.png.
--check: exit 1 unless the budget closes to 1e-10 and the share of each size's inflow that lies
on the bed rises with the size, from the finest class to the coarsest particle bin.
--study: per run (ee: every size Eulerian; cutNN: the cut at NN um) its wall time and, against
ee, the head position at 10/20/30 s, the deposit per size group (L1 difference over ee's total)
and the suspended mass at the end; writes STUDY_DIR/study.csv.
"""
import csv
import json
import math
import os
import sys
import tomllib

GROUPS_UM = [1, 2.3, 5.2, 12, 25, 50, 100, 200]


def table(path):
    """Rows of a CSV file whose first line is a '# ...' comment, as dicts of floats."""
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(lines)]


def timeseries(run):
    rows = list(csv.DictReader(open(f"{run}/timeseries.csv")))
    return [{k: float(v) for k, v in r.items()} for r in rows]


def at_time(rows, key, tq):
    """The value of key in the row nearest tq (NaN when the run ended before)."""
    if not rows or rows[-1]["time"] < tq - 1e-9:
        return float("nan")
    return min(rows, key=lambda r: abs(r["time"] - tq))[key]


def sci(v):
    """v in %.3e, with what is below 1e-30 (round-off ahead of the current) as 0."""
    return f"{v:.3e}" if abs(v) >= 1e-30 else "0"


def group_of(d_um):
    for k in range(len(GROUPS_UM) - 1):
        if d_um < GROUPS_UM[k + 1] * (1 + 1e-9):
            return k
    return len(GROUPS_UM) - 2


def group_name(k):
    return f"{GROUPS_UM[k]:g}-{GROUPS_UM[k + 1]:g} um"


def deposit_lines(run, tag):
    """Span-integrated deposit [kg/m] per size group against x, classes and particles, and the x
    centres; also which groups are Eulerian."""
    summary = json.load(open(f"{run}/summary.json"))
    dep = table(f"{run}/samples/deposit_{tag}.csv")
    xs = sorted({r["x"] for r in dep})
    zs = sorted({r["z"] for r in dep})
    dz = zs[1] - zs[0] if len(zs) > 1 else 0.2
    index = {x: i for i, x in enumerate(xs)}
    lines, eulerian = {}, set()
    for name, b in summary.get("scalar_budget", {}).items():
        if f"deposit_{name}" not in dep[0]:
            continue
        k = group_of(1e6 * b["diameter"])
        eulerian.add(k)
        line = lines.setdefault(k, [0.0] * len(xs))
        for r in dep:
            line[index[r["x"]]] += r[f"deposit_{name}"] * dz
    ppath = f"{run}/samples/particle_deposit_{tag}.csv"
    if os.path.exists(ppath):
        pdep = table(ppath)
        for name, b in summary.get("particle_budget", {}).items():
            k = group_of(1e6 * 0.5 * (b["d_min"] + b["d_max"]))
            line = lines.setdefault(k, [0.0] * len(xs))
            for r in pdep:
                line[index[r["x"]]] += r[f"deposit_{name}"] * dz
    return xs, lines, eulerian


def mean_distance(xs, line):
    dx = xs[1] - xs[0]
    m = sum(line) * dx
    return m, (sum(x * v for x, v in zip(xs, line)) * dx / m if m > 0 else float("nan"))


def grain_densities(run):
    """Each scalar's grain density [kg/m3], from the run's resolved configuration."""
    with open(f"{run}/config.resolved.toml", "rb") as f:
        cfg = tomllib.load(f)
    return {s["name"]: s.get("grain_density", 2650.0) for s in cfg.get("scalars", [])}


def suspended_mass(run, rows):
    """Suspended sediment [kg] at the last row: classes (volume x grain density) and particles."""
    summary = json.load(open(f"{run}/summary.json"))
    r = rows[-1]
    rho = grain_densities(run)
    m = sum(r[f"suspended_{n}"] * rho[n] for n in summary.get("scalar_budget", {}))
    m += sum(v for k, v in r.items() if k.startswith("particle_suspended_"))
    return m


def study(folder):
    names = sorted(n for n in os.listdir(folder) if os.path.exists(f"{folder}/{n}/summary.json"))
    if "ee" not in names:
        print(f"{folder}: no finished reference run 'ee' yet")
        return 1
    ref_rows = timeseries(f"{folder}/ee")
    xs_ref, ref_lines, _ = deposit_lines(f"{folder}/ee", "final")
    ref_total = {k: sum(v) for k, v in ref_lines.items()}
    ref_susp = suspended_mass(f"{folder}/ee", ref_rows)
    out = []
    for n in names:
        run = f"{folder}/{n}"
        s = json.load(open(f"{run}/summary.json"))
        rows = timeseries(run)
        xs, lines, eul = deposit_lines(run, "final")
        row = {"run": n, "status": s.get("status", ""), "t_end": s["time"], "wall_s": s["wall_seconds"]}
        for tq in (10, 20, 30):
            h, h0 = at_time(rows, "front_position", tq), at_time(ref_rows, "front_position", tq)
            row[f"head_{tq}s"] = h
            row[f"head_{tq}s_rel_err"] = (h - h0) / h0 if h0 == h0 and h0 > 0 else float("nan")
        for k in sorted(ref_lines):
            a = lines.get(k, [0.0] * len(xs))
            same = len(a) == len(ref_lines[k]) and ref_total[k] > 0
            row[f"deposit_{group_name(k)}_L1"] = (sum(abs(p - q) for p, q in zip(a, ref_lines[k])) / ref_total[k]
                                                  if same else float("nan"))
            row[f"deposit_{group_name(k)}_phase"] = "E" if k in eul else "L"
        sm = suspended_mass(run, rows)
        row["suspended_kg"] = sm
        same_end = s["time"] == json.load(open(f"{folder}/ee/summary.json"))["time"]
        row["suspended_rel_err"] = (sm - ref_susp) / ref_susp if same_end else float("nan")
        out.append(row)
    keys = list(out[0])
    for r in out[1:]:
        keys += [k for k in r if k not in keys]
    with open(f"{folder}/study.csv", "w") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in out:
            w.writerow(r)
    for r in out:
        deps = ", ".join(f"{k[8:-3]} {r[k]:.3f}{r[k[:-3] + '_phase']}" for k in r if k.endswith("_L1"))
        print(f"{r['run']:>6} ({r['status']}, t = {r['t_end']:g} s, {r['wall_s']:.0f} s wall): head 10/20/30 s "
              f"{r['head_10s']:.3f}/{r['head_20s']:.3f}/{r['head_30s']:.3f} m "
              f"({100 * r['head_10s_rel_err']:+.1f}/{100 * r['head_20s_rel_err']:+.1f}/{100 * r['head_30s_rel_err']:+.1f} %), "
              f"suspended {r['suspended_kg']:.4g} kg ({100 * r['suspended_rel_err']:+.1f} %); deposit L1 per group "
              f"(E: Eulerian, L: particles): {deps}")
    print(f"table: {folder}/study.csv")
    return 0


def main(argv):
    if "--study" in argv:
        return study(argv[argv.index("--study") + 1])
    check = "--check" in argv
    if check:
        argv.remove("--check")
    ee = None
    if "--ee" in argv:
        q = argv.index("--ee")
        ee = argv[q + 1]
        del argv[q:q + 2]
    run = argv[0] if argv else "runs/hybrid_channel"
    summary = json.load(open(f"{run}/summary.json"))
    rows = timeseries(run)
    print(f"{run} (t = {summary['time']:g} s, {summary['wall_seconds']:.0f} s wall):")
    for tq in (1, 10, 20, 30):
        print(f"  head at t = {tq} s: {at_time(rows, 'front_position', tq):.3f} m")
    xs, lines, eul = deposit_lines(run, "final")
    means = {}
    for k in sorted(lines):
        m, xbar = mean_distance(xs, lines[k])
        means[k] = xbar
        print(f"  {group_name(k):>12} ({'classes' if k in eul else 'particles'}): deposit {m:.4g} kg, mean distance {xbar:.3f} m")
    mb = summary.get("sediment_mass_budget")
    if mb:
        print(f"  sediment budget (kg): in {mb['initial'] + mb['inflow']:.5g} = classes suspended {mb['classes_suspended']:.5g} "
              f"+ bed {mb['classes_bed']:.5g} + out {mb['classes_outflow']:.5g}, particles suspended "
              f"{mb['particles_suspended']:.5g} + bed {mb['particles_bed']:.5g} + out {mb['particles_removed']:.5g}; "
              f"closes to {mb['relative_error']:.2e}")
    bed = table(f"{run}/samples/bed_final.csv")
    top = max(bed, key=lambda r: r["thickness"])
    print(f"  thickest bed: {1e3 * top['thickness']:.3f} mm at x = {top['x']:.3f} m "
          f"({1e3 * top['thickness_classes']:.3f} mm of classes, {1e3 * top['thickness_particles']:.3f} mm of particles)")
    qe, qp = table(f"{run}/samples/channel_final.csv"), table(f"{run}/samples/particle_channel_final.csv")
    for xq in (0.25, 0.5, 1.0, 2.0):
        i = min(range(len(qe)), key=lambda k: abs(qe[k]["x"] - xq))
        tot = qe[i]["qs_total"] + qp[i]["qs_particles"]
        print(f"  Q_s at x = {qe[i]['x']:.3f} m: fines {sci(qe[i]['qs_total'])}, particles {sci(qp[i]['qs_particles'])} m2/s"
              + (f" ({qp[i]['qs_particles'] / tot:.3f} particles)" if tot > 1e-15 else ""))
    tags = [t for t in ("t00001.000", "t00010.000", "t00020.000", "t00030.000") if os.path.exists(f"{run}/samples/side_{t}.csv")]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("  (matplotlib not found: no figures)")
        plt = None
    if plt and tags:
        fig, axs = plt.subplots(len(tags), 3, figsize=(15, 2.2 * len(tags)), squeeze=False, sharex=True, sharey=True)
        for row, t in enumerate(tags):
            with open(f"{run}/samples/side_{t}.csv") as f:
                lines_ = [l for l in f if not l.startswith("#")]
            xc = [float(v) for v in lines_[0].split(",")]
            yc = [float(v) for v in lines_[1].split(",")]
            c = [[float(v) for v in l.split(",")] for l in lines_[2:]]
            axs[row][0].pcolormesh(xc, yc, c, shading="auto", cmap="viridis", vmin=0)
            p = table(f"{run}/samples/particles_{t}.csv")
            px, py = [r["x"] for r in p], [r["y"] for r in p]
            sc = axs[row][1].scatter(px, py, c=[r["age"] for r in p], s=2, cmap="plasma")
            fig.colorbar(sc, ax=axs[row][1], label="age [s]")
            sd = axs[row][2].scatter(px, py, c=[1e6 * r["diameter"] for r in p], s=[0.02 * (1e6 * r["diameter"]) for r in p],
                                     cmap="cividis", vmin=12, vmax=200)
            fig.colorbar(sd, ax=axs[row][2], label="d [um]")
            axs[row][0].set_ylabel(f"t = {float(t[1:]):g} s\ny [m]")
        for col, title in enumerate(("(a) fine concentration (span-averaged)", "(b) particles by age", "(c) particles by size")):
            axs[0][col].set_title(title)
            axs[-1][col].set_xlabel("x [m]")
        axs[0][0].set_ylim(0, 0.12)
        reach = max((r["front_position"] for r in rows), default=xs[-1])
        axs[0][0].set_xlim(0, min(xs[-1], 1.25 * reach + 0.1))
        fig.tight_layout()
        fig.savefig(f"{run}/fig13_side_views.png", dpi=110)
    if plt:
        fig, ax = plt.subplots(figsize=(7, 4))
        for k in sorted(lines):
            ax.semilogy(xs, [max(v, 1e-12) for v in lines[k]], label=f"{group_name(k)} ({'E' if k in eul else 'L'})")
        ax.set_ylim(bottom=1e-7)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("deposit per unit length [kg/m]")
        ax.set_title(f"Fig. 14: deposit per size group, t = {summary['time']:g} s (E: classes, L: particles)")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(f"{run}/fig14_deposit.png", dpi=120)
        fig, ax = plt.subplots(figsize=(7, 4))
        t = [r["time"] for r in rows]
        s = summary.get("scalar_budget", {})
        rho = grain_densities(run)
        susp_c = [sum(r[f"suspended_{n}"] * rho[n] for n in s) for r in rows]
        bed_c = [sum(r[f"bed_{n}"] * rho[n] for n in s) for r in rows]
        susp_p = [sum(v for k, v in r.items() if k.startswith("particle_suspended_")) for r in rows]
        bed_p = [sum(v for k, v in r.items() if k.startswith("particle_bed_")) for r in rows]
        for y, lab in ((susp_c, "classes suspended"), (bed_c, "classes bed"), (susp_p, "particles suspended"), (bed_p, "particles bed")):
            ax.plot(t, y, label=lab)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("mass [kg]")
        ax.legend()
        fig.tight_layout()
        fig.savefig(f"{run}/budget.png", dpi=120)
    if ee:
        big = [k for k in lines if GROUPS_UM[k] >= 100]
        coarse = [sum(lines[k][i] for k in big) for i in range(len(xs))]
        xe, le, _ = deposit_lines(ee, "final")
        eline = [sum(v[i] for v in le.values()) for i in range(len(xe))]
        mh, xh = mean_distance(xs, coarse)
        me, xbe = mean_distance(xe, eline)
        print(f"  Fig. 15: deposit >= 100 um {mh:.4g} kg, mean distance {xh:.3f} m; EE 100 um run {me:.4g} kg, {xbe:.3f} m")
        if plt:
            fig, ax = plt.subplots(figsize=(7, 4))
            ax.plot(xs, [v / mh for v in coarse] if mh > 0 else coarse, label="particles >= 100 um (hybrid)")
            ax.plot(xe, [v / me for v in eline] if me > 0 else eline, "--", label="Eulerian 100 um run (bed)")
            reach = max(xh, xbe)
            ax.set_xlim(0, 3 * reach if reach == reach else xs[-1])
            ax.set_xlabel("x [m]")
            ax.set_ylabel("deposit per unit length / total [1/m]")
            ax.set_title("Fig. 15: coarse deposit, hybrid against Eulerian 100 um")
            ax.legend()
            fig.tight_layout()
            fig.savefig(f"{run}/fig15_coarse_deposit.png", dpi=120)
    if plt:
        print(f"  figures: {run}/fig13_side_views.png, fig14_deposit.png, budget.png" + (", fig15_coarse_deposit.png" if ee else ""))
    if check:
        ok = mb is not None and mb["relative_error"] < 1e-10
        shares = []  # (diameter, share of the inflow on the bed): classes, then particle bins
        for b in summary.get("scalar_budget", {}).values():
            if b["diameter"] > 0 and b["inflow"] > 0:
                shares.append((b["diameter"], b["bed"] / b["inflow"]))
        for b in summary.get("particle_budget", {}).values():
            if b["injected"] > 0:
                shares.append((0.5 * (b["d_min"] + b["d_max"]), b["bed"] / b["injected"]))
        shares.sort()
        rising = len(shares) >= 2 and all(a[1] < b[1] for a, b in zip(shares, shares[1:]))
        print("  bed share of the inflow per size (fine to coarse): " + ", ".join(f"{v:.3g}" for _, v in shares))
        print(f"  check: budget {'ok' if ok else 'FAILED'}, bed share rising with size across classes and particles "
              f"{'ok' if rising else 'FAILED'}")
        return 0 if ok and rising else 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
