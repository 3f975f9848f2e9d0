#!/usr/bin/env python3
"""The settling sphere's velocity history against the drag law (cases/settling_sphere).

Usage: python3 cases/settling_sphere/compare.py [RUN_DIR] [--check TOL]   (default runs/settling_sphere)
Reads RUN_DIR/timeseries.csv and config.resolved.toml; integrates dv/dt = g' - v / tau(Re) with
RK4 for the run's drag law; prints the terminal velocity of the run and of the law and the
largest difference of the histories; writes RUN_DIR/settling.png when matplotlib is there.
With --check TOL it exits with status 1 when that difference exceeds TOL times the terminal
velocity (the validation test uses it).
"""
import csv
import math
import sys
import tomllib

args = sys.argv[1:]
tol = None
if "--check" in args:
    tol = float(args[args.index("--check") + 1])
    del args[args.index("--check"):args.index("--check") + 2]
run = args[0] if args else "runs/settling_sphere"
cfg = tomllib.load(open(f"{run}/config.resolved.toml", "rb"))
rows = list(csv.DictReader(open(f"{run}/timeseries.csv")))
t = [float(r["time"]) for r in rows]
v = [-float(r["particle_velocity_y"]) for r in rows]

nu, rho = cfg["fluid"]["viscosity"], cfg["fluid"]["density"]
g = cfg["domain"]["gravity"]
p = cfg["particles"]
rho_p = p["materials"][0]["density"]
d = p["injection"][0]["diameter"]
mu = nu * rho
law = p["drag"]
inertia = rho_p / (rho_p + p["added_mass"] * rho)  # added mass: m / (m + C_A m_fluid)


def factor(re):  # drag correction f = C_D Re / 24
    if law == "stokes" or re == 0:
        return 1.0
    return 1 + 0.15 * re**0.687 if re < 1000 else 0.44 * re / 24


def accel(w):
    return inertia * (g * (1 - rho / rho_p) - 18 * mu * factor(w * d / nu) / (rho_p * d * d) * w)


ref, w, tk = [], 0.0, 0.0
for target in t:
    while tk < target - 1e-15:
        h = min(1e-6, target - tk)
        k1 = accel(w); k2 = accel(w + h / 2 * k1); k3 = accel(w + h / 2 * k2); k4 = accel(w + h * k3)
        w += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        tk += h
    ref.append(w)
w_law = ref[-1]
worst = max(abs(a - b) for a, b in zip(v, ref))
print(f"drag {law}: terminal velocity {v[-1]:.7g} m/s (law {w_law:.7g}, Re_p = {w_law * d / nu:.3f}); "
      f"largest history difference {worst / w_law:.2e} of it")
if tol is not None and not worst <= tol * w_law:
    print(f"FAIL: the history differs by more than {tol:g} of the terminal velocity")
    sys.exit(1)
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot([1e3 * x for x in t], [1e3 * x for x in ref], "k-", label=f"{law} drag law (RK4)")
    ax.plot([1e3 * x for x in t], [1e3 * x for x in v], "o", ms=3, mfc="none", label="turbid, one DEM particle")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("settling velocity [mm/s]")
    ax.set_title(f"{1e6 * d:.0f} um quartz sphere in still water")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{run}/settling.png", dpi=120)
    print(f"figure: {run}/settling.png")
except ImportError:
    pass
