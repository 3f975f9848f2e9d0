"""Fluidised bed: the pressure drop across the bed against its buoyant weight per area.
Reads RUN/timeseries.csv and RUN/config.resolved.toml, prints the time mean of
dp / (W / A) over a window (default: the last half of the run), with W = M g (1 - rho_f / rho_p)
the bed's buoyant weight and A the cross-section, and the particles' mean height (from their
potential energy); writes RUN/bed.png (dp / (W / A) and the mean height against time).
Usage: /usr/bin/python3 cases/fluidized_bed/compare.py RUN [--window T0 T1] [--check TOL]
(--check: exit 1 when the mean ratio is more than TOL from 1)."""
import csv
import sys
import tomllib

argv = sys.argv[1:]
tol = window = None
if "--check" in argv:
    q = argv.index("--check")
    tol = float(argv[q + 1])
    del argv[q:q + 2]
if "--window" in argv:
    q = argv.index("--window")
    window = (float(argv[q + 1]), float(argv[q + 2]))
    del argv[q:q + 3]
run = argv[0] if argv else "runs/fluidized_bed"
cfg = tomllib.load(open(f"{run}/config.resolved.toml", "rb"))
rows = list(csv.DictReader(open(f"{run}/timeseries.csv")))
L = cfg["domain"]["length"]
g = cfg["domain"]["gravity"]
rho_f = cfg["fluid"]["density"]
rho_p = cfg["particles"]["materials"][0]["density"]
vertical = cfg["domain"].get("vertical", "y")
area = L[1] * L[2] if vertical == "x" else L[0] * L[2]
t = [float(r["time"]) for r in rows]
mass = [float(r["particle_mass"]) for r in rows]
ratio = [float(r["pressure_drop"]) / (m * g * (1 - rho_f / rho_p) / area) if m > 0 else 0.0 for r, m in zip(rows, mass)]
height = [float(r["particle_potential_energy"]) / (m * g) if m > 0 else 0.0 for r, m in zip(rows, mass)]
t0, t1 = window if window else (0.5 * t[-1], t[-1])
sel = [i for i, ti in enumerate(t) if t0 <= ti <= t1]
mean = sum(ratio[i] for i in sel) / len(sel)
hmean = sum(height[i] for i in sel) / len(sel)
spread = (sum((ratio[i] - mean) ** 2 for i in sel) / len(sel)) ** 0.5
print(f"{run}: {len(sel)} rows in [{t0:g}, {t1:g}] s: pressure drop / buoyant bed weight per area = {mean:.4f} "
      f"(r.m.s. {spread:.3f}); bed weight per area {mass[-1] * g * (1 - rho_f / rho_p) / area:.1f} Pa; "
      f"mean particle height {1e3 * hmean:.1f} mm")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 1, figsize=(6, 5), sharex=True)
    ax[0].plot(t, ratio, "k-", lw=0.8)
    ax[0].axhline(1.0, color="r", ls=":", lw=0.8)
    ax[0].set_ylabel("dp / (W / A)")
    ax[1].plot(t, [1e3 * h for h in height], "b-", lw=0.8)
    ax[1].set_ylabel("mean particle height [mm]")
    ax[1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(f"{run}/bed.png", dpi=120)
    print(f"wrote {run}/bed.png")
except ImportError:
    pass
if tol is not None and abs(mean - 1.0) > tol:
    print(f"FAIL: the ratio {mean:.4f} is more than {tol:g} from 1")
    sys.exit(1)
