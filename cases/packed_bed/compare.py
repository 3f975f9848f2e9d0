"""Packed bed against Ergun (1952): runs cases/packed_bed at three pressure gradients, reads the
steady superficial velocity U and the bed's fluid fraction eps from each run's timeseries.csv,
and compares the imposed gradient G = -dp/dx / rho with Ergun's at that U:
    G_Ergun = [150 mu (1 - eps)^2 U / (eps^3 d^2) + 1.75 rho (1 - eps) U^2 / (eps^3 d)] / rho.
Usage: /usr/bin/python3 cases/packed_bed/compare.py [BUILD_DIR or TURBID] [--check TOL]
(--check: exit 1 when a deviation exceeds TOL, e.g. 0.05). Writes runs/packed_bed_G*/ (in the
current folder) and prints a table."""
import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
argv = sys.argv[1:]
tol = None
if "--check" in argv:
    q = argv.index("--check")
    tol = float(argv[q + 1])
    del argv[q:q + 2]
where = argv[0] if argv else os.path.join(ROOT, "build")
turbid = where if os.path.isfile(where) else os.path.join(where, "turbid")
rho, nu, d = 998.2, 1.0e-6, 0.3e-3
mu = rho * nu

rows = []
for G in (0.3, 1.5, 5.0):
    out = os.path.join("runs", f"packed_bed_G{G:g}")
    subprocess.run([turbid, "run", os.path.join(HERE, "case.toml"), "-q", "--overwrite",
                    "--output", out, "--set", f"domain.body_force=[{G},0.0,0.0]"], check=True)
    last = list(csv.DictReader(open(os.path.join(out, "timeseries.csv"))))[-1]
    eps, U = float(last["fluid_fraction"]), float(last["superficial_velocity_x"])
    g_ergun = (150 * mu * (1 - eps) ** 2 * U / (eps ** 3 * d * d) + 1.75 * rho * (1 - eps) * U * U / (eps ** 3 * d)) / rho
    rows.append((G, U, eps, U / eps * d / nu, g_ergun, g_ergun / G - 1))

print("G [m/s2]  U [m/s]     eps     Re_p    G_Ergun(U) [m/s2]  deviation")
for G, U, eps, re, ge, dev in rows:
    print(f"{G:8.3g}  {U:.4e}  {eps:.4f}  {re:6.2f}  {ge:17.4g}  {100 * dev:+8.2f} %")
worst = max(abs(r[-1]) for r in rows)
if tol is not None and worst > tol:
    print(f"FAIL: deviation {100 * worst:.2f} % > {100 * tol:g} %")
    sys.exit(1)
