"""Plots a DEM run's time series: particle count, kinetic energy, contacts.
Usage: /usr/bin/python3 cases/dem_settle_box/plot.py RUN_DIR"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

run = sys.argv[1] if len(sys.argv) > 1 else "runs/dem_settle_box"
rows = list(csv.DictReader(open(f"{run}/timeseries.csv")))
t = [float(r["time"]) for r in rows]
fig, ax = plt.subplots(3, 1, figsize=(6, 7), sharex=True)
ax[0].plot(t, [float(r["particles"]) for r in rows])
ax[0].set_ylabel("particles")
ax[1].semilogy(t, [max(float(r["particle_kinetic_energy"]), 1e-12) for r in rows], label="translational")
ax[1].semilogy(t, [max(float(r["particle_rotational_energy"]), 1e-12) for r in rows], label="rotational")
ax[1].set_ylabel("kinetic energy (J)")
ax[1].legend()
ax[2].plot(t, [float(r["particle_contacts"]) for r in rows], label="particle-particle")
ax[2].plot(t, [float(r["particle_wall_contacts"]) for r in rows], label="particle-wall")
ax[2].set_ylabel("contacts")
ax[2].set_xlabel("time (s)")
ax[2].legend()
fig.tight_layout()
fig.savefig(f"{run}/timeseries.png", dpi=120)
print(f"wrote {run}/timeseries.png")
