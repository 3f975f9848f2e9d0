"""Particle channel: deposit per size bin against distance, the particle budget in time, the
particles' share of the suspended load and the head position, from one run folder.
Prints per bin the deposited mass and its mass-weighted mean distance from the inlet, the
particles' share of Q_s at a few stations, the head position at the sample times and the
budget's closure; writes RUN/particle_deposit.png, RUN/particle_budget.png,
RUN/particle_share.png.
Usage: /usr/bin/python3 cases/particle_channel/figures.py RUN [--tag TAG] [--check] [--compare RUN2]
(TAG: the sample, default final; --check: exit 1 unless the budget closes to 1e-10 and a larger
share of the injected mass lies on the bed in each coarser bin: coarser grains settle faster;
--compare: RUN2's deposits dashed on RUN's deposit figure)."""
import csv
import json
import sys

argv = sys.argv[1:]
check = "--check" in argv
if check:
    argv.remove("--check")
tag = "final"
other = None
if "--compare" in argv:
    q = argv.index("--compare")
    other = argv[q + 1]
    del argv[q:q + 2]
if "--tag" in argv:
    q = argv.index("--tag")
    tag = argv[q + 1]
    del argv[q:q + 2]
run = argv[0] if argv else "runs/particle_channel"


def table(path):
    """Rows of a CSV file whose first line is a '# ...' comment, as dicts of floats."""
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(lines)]


summary = json.load(open(f"{run}/summary.json"))
budget = summary["particle_budget"]
bins = list(budget)
dep = table(f"{run}/samples/particle_deposit_{tag}.csv")
xs = sorted({r["x"] for r in dep})
zs = sorted({r["z"] for r in dep})
dx = xs[1] - xs[0]
dz = zs[1] - zs[0] if len(zs) > 1 else 1.0


def deposit_lines(rows):
    """Span-integrated deposit per unit length of channel [kg/m] per bin."""
    line = {b: [0.0] * len(xs) for b in bins}
    index = {x: i for i, x in enumerate(xs)}
    for r in rows:
        for b in bins:
            line[b][index[r["x"]]] += r[f"deposit_{b}"] * dz
    return line


line = deposit_lines(dep)
print(f"{run} (sample {tag}, t = {summary['time']:g} s):")
means = []
for b in bins:
    m = sum(line[b]) * dx
    xbar = sum(x * v for x, v in zip(xs, line[b])) * dx / m if m > 0 else float("nan")
    means.append(xbar)
    e = budget[b]
    share = e["bed"] / e["injected"] if e["injected"] > 0 else float("nan")
    print(f"  bin {b:>12}: injected {e['injected']:.4g} kg, suspended {e['suspended']:.4g}, bed {e['bed']:.4g} "
          f"({share:.3f} of it), out {e['removed']:.4g}; deposit in the sample {m:.4g} kg, mean distance {xbar:.3f} m")
err = summary["particle_budget_relative_error"]
print(f"  particle budget closure (worst bin): {err:.2e}")

qs_p = table(f"{run}/samples/particle_channel_{tag}.csv")
qs_e = table(f"{run}/samples/channel_{tag}.csv")
share = []
for rp, re in zip(qs_p, qs_e):
    total = rp["qs_particles"] + re["qs_total"]
    share.append(rp["qs_particles"] / total if total > 1e-12 else float("nan"))
for xq in (0.25, 0.5, 1.0, 2.0):
    i = min(range(len(qs_p)), key=lambda k: abs(qs_p[k]["x"] - xq))
    print(f"  particles' share of Q_s at x = {qs_p[i]['x']:.3f} m: {share[i]:.3f}")

rows = list(csv.DictReader(open(f"{run}/timeseries.csv")))
t = [float(r["time"]) for r in rows]
front = [float(r["front_position"]) for r in rows]
for tq in (5, 10, 20, 30):
    if t[-1] >= tq:
        i = min(range(len(t)), key=lambda k: abs(t[k] - tq))
        print(f"  head at t = {t[i]:g} s: {front[i]:.3f} m")

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for k, b in enumerate(bins):
        ax.plot(xs, line[b], color=f"C{k}", label=b)
    if other:
        second = deposit_lines(table(f"{other}/samples/particle_deposit_{tag}.csv"))
        for k, b in enumerate(bins):
            ax.plot(xs, second[b], "--", color=f"C{k}", label=f"{b} ({other.rstrip('/').split('/')[-1]})")
    peak = max(max(v) for v in line.values())
    reach = max((x for b in bins for x, v in zip(xs, line[b]) if v > 1e-3 * peak), default=xs[-1])
    ax.set_xlim(0, min(xs[-1], 1.5 * reach))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("deposit per unit length [kg/m]")
    ax.set_title(f"particle deposit per size bin, t = {summary['time']:g} s")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{run}/particle_deposit.png", dpi=120)

    fig, ax = plt.subplots(figsize=(7, 4))
    for b in bins:
        for what, style in (("suspended", "-"), ("bed", "--"), ("removed", ":")):
            ax.plot(t, [float(r[f"particle_{what}_{b}"]) for r in rows], style, label=f"{b} {what}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("mass [kg]")
    ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(f"{run}/particle_budget.png", dpi=120)

    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    ax[0].plot([r["x"] for r in qs_p], share)
    ax[0].set_ylabel("particles' share of Q_s")
    ax[1].plot(t, front)
    ax[1].set_xlabel("t [s] (lower), x [m] (upper)")
    ax[1].set_ylabel("head position [m]")
    fig.tight_layout()
    fig.savefig(f"{run}/particle_share.png", dpi=120)
    print(f"  figures: {run}/particle_deposit.png, particle_budget.png, particle_share.png")
except ImportError:
    print("  (matplotlib not found: no figures)")

if check:
    ok = err < 1e-10
    shares = [budget[b]["bed"] / budget[b]["injected"] for b in bins if budget[b]["injected"] > 0]
    ordered = len(shares) >= 2 and all(a < b for a, b in zip(shares, shares[1:]))  # fine to coarse: rising
    print(f"  check: budget {'ok' if ok else 'FAILED'}, bed share rising with size {'ok' if ordered else 'FAILED'}")
    sys.exit(0 if ok and ordered else 1)
