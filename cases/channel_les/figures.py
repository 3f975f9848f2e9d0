"""Periodic channel at Re_tau = 180: the mean-velocity and r.m.s. profiles of a run's time
statistics (RUN/statistics/profiles_TAG.csv, averaged over x, z and time) in wall units, against
the log law u+ = ln(y+)/0.41 + 5.2 and the DNS of Moser, Kim & Mansour (1999, data/).
Both walls are folded onto one half channel (the mean of y and 2h - y). u_tau is the one the
driving pressure gradient imposes in a statistically steady channel, sqrt(f h) (f =
domain.body_force[0]); the one of the mean wall shear, sqrt(nu dU/dy at the wall), from the
first cell centre, is printed beside it, with the friction Reynolds numbers.
Prints a table at the DNS's y+ in 30-100 (LES, log law, DNS, deviations) and the r.m.s. peaks;
writes RUN/channel_profiles.png when matplotlib is there.
Usage: /usr/bin/python3 cases/channel_les/figures.py RUN [--tag TAG] [--check TOL] [--check-dns TOL]
       [--check-re-tau TOL]
(--check TOL: exit 1 unless u+ is within TOL (relative, e.g. 0.05) of the log law at every
y+ in [30, 100] of the DNS table, interpolated linearly in ln y+ between cell centres;
--check-dns TOL: the same against the DNS; --check-re-tau TOL: exit 1 unless the wall shear's
u_tau is within TOL of sqrt(f h))."""
import csv
import math
import os
import sys

argv = sys.argv[1:]


def option(name, default, convert=str):
    """The value after --name in argv (removed from it), or default."""
    if name not in argv:
        return default
    q = argv.index(name)
    value = convert(argv[q + 1])
    del argv[q:q + 2]
    return value


tol = option("--check", None, float)
dns_tol = option("--check-dns", None, float)
re_tol = option("--check-re-tau", None, float)
tag = option("--tag", "final")
run = argv[0] if argv else "runs/channel_les"
here = os.path.dirname(os.path.abspath(__file__))


def table(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def resolved(path):
    """domain.length, domain.body_force and fluid.viscosity from config.resolved.toml."""
    vals = {}
    section = ""
    for line in open(path):
        line = line.split("#")[0].strip()
        if line.startswith("["):
            section = line.strip("[]")
        elif "=" in line:
            k, v = (s.strip() for s in line.split("=", 1))
            vals[f"{section}.{k}"] = v
    nums = lambda s: [float(x) for x in s.strip("[]").split(",")]
    return nums(vals["domain.length"]), nums(vals["domain.body_force"])[0], float(vals["fluid.viscosity"])


length, force, nu = resolved(f"{run}/config.resolved.toml")
h = 0.5 * length[1]
rows = table(f"{run}/statistics/profiles_{tag}.csv")
ny = len(rows)
col = lambda name: [float(r[name]) for r in rows]
y, u, ur, vr, wr, uv = col("y"), col("u_mean"), col("u_rms"), col("v_rms"), col("w_rms"), col("uv")
# Fold the upper half onto the lower one (v and uv change sign across the centreline).
half = ny // 2
fold = lambda a, sign=1.0: [0.5 * (a[j] + sign * a[ny - 1 - j]) for j in range(half)]
yl = [0.5 * (y[j] + 2 * h - y[ny - 1 - j]) for j in range(half)]
U, UR, VR, WR, UV = fold(u), fold(ur), fold(vr), fold(wr), fold(uv, -1.0)
u_tau = math.sqrt(force * h)
u_tau_wall = math.sqrt(nu * U[0] / yl[0])
window = open(f"{run}/statistics/profiles_{tag}.csv").readline().strip("# \n")
print(f"{run}: {window}")
print(f"u_tau = sqrt(f h) = {u_tau:.5g} m/s (Re_tau {u_tau * h / nu:.1f}); from the mean wall shear "
      f"{u_tau_wall:.5g} m/s (Re_tau {u_tau_wall * h / nu:.1f})")
yp = [v * u_tau / nu for v in yl]
Up = [v / u_tau for v in U]
dns = table(os.path.join(here, "data", "mkm1999_chan180.csv"))


def at(yq):
    """u+ of the LES at y+ = yq, linear in ln y+ between cell centres."""
    for j in range(half - 1):
        if yp[j] <= yq <= yp[j + 1]:
            w = (math.log(yq) - math.log(yp[j])) / (math.log(yp[j + 1]) - math.log(yp[j]))
            return (1 - w) * Up[j] + w * Up[j + 1]
    return float("nan")


worst_log = worst_dns = 0.0
print(f"{'y+':>7} {'u+ LES':>8} {'log law':>8} {'DNS':>8} {'vs log':>8} {'vs DNS':>8}")
for r in dns:
    yq, ud = float(r["y_plus"]), float(r["u_plus"])
    if not 30.0 <= yq <= 100.0:
        continue
    ul, ulog = at(yq), math.log(yq) / 0.41 + 5.2
    worst_log = max(worst_log, abs(ul / ulog - 1))
    worst_dns = max(worst_dns, abs(ul / ud - 1))
    print(f"{yq:7.2f} {ul:8.3f} {ulog:8.3f} {ud:8.3f} {100 * (ul / ulog - 1):7.2f}% {100 * (ul / ud - 1):7.2f}%")
print(f"largest deviation at y+ 30-100: {100 * worst_log:.2f} % from the log law, {100 * worst_dns:.2f} % from the DNS")
peak = max(range(half), key=lambda j: UR[j])
dpeak = max(dns, key=lambda r: float(r["uu_plus"]))
print(f"u'+ peak {UR[peak] / u_tau:.3f} at y+ {yp[peak]:.1f} (DNS {math.sqrt(float(dpeak['uu_plus'])):.3f} at "
      f"{float(dpeak['y_plus']):.1f}); v'+, w'+ at the centre-most row {VR[-1] / u_tau:.3f}, {WR[-1] / u_tau:.3f} "
      f"(DNS {math.sqrt(float(dns[-1]['vv_plus'])):.3f}, {math.sqrt(float(dns[-1]['ww_plus'])):.3f})")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
    a.semilogx([float(r["y_plus"]) for r in dns[1:]], [float(r["u_plus"]) for r in dns[1:]], "k-", label="DNS, MKM 1999")
    a.semilogx(yp, Up, "o", label="LES")
    ys = [10 ** (0.5 + 0.02 * q) for q in range(90)]
    a.semilogx(ys, [math.log(v) / 0.41 + 5.2 for v in ys], "k--", label="log law")
    a.set_xlabel("y+"), a.set_ylabel("u+"), a.legend()
    for name, mine in (("uu_plus", UR), ("vv_plus", VR), ("ww_plus", WR)):
        b.plot([float(r["y_plus"]) for r in dns], [math.sqrt(float(r[name])) for r in dns], "k-")
        b.plot(yp, [v / u_tau for v in mine], "o", label=name[:2] + "' LES")
    b.plot(yp, [-v / u_tau ** 2 for v in UV], "s", label="-u'v'+ LES")
    b.plot([float(r["y_plus"]) for r in dns], [-float(r["uv_plus"]) for r in dns], "k:")
    b.set_xlabel("y+"), b.set_ylabel("r.m.s. / u_tau"), b.legend()
    fig.tight_layout()
    fig.savefig(f"{run}/channel_profiles.png", dpi=120)
    print(f"figure: {run}/channel_profiles.png")
except ImportError:
    pass
failed = False
if tol is not None and not worst_log <= tol:
    print(f"FAIL: u+ deviates {100 * worst_log:.2f} % from the log law at y+ 30-100 (allowed {100 * tol:g} %)")
    failed = True
if dns_tol is not None and not worst_dns <= dns_tol:
    print(f"FAIL: u+ deviates {100 * worst_dns:.2f} % from the DNS at y+ 30-100 (allowed {100 * dns_tol:g} %)")
    failed = True
if re_tol is not None and not abs(u_tau_wall / u_tau - 1) <= re_tol:
    print(f"FAIL: the wall shear's u_tau is {100 * (u_tau_wall / u_tau - 1):.2f} % from sqrt(f h) (allowed {100 * re_tol:g} %)")
    failed = True
sys.exit(1 if failed else 0)
