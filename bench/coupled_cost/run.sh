#!/usr/bin/env bash
# What coupling costs: the fluidised bed (cases/fluidized_bed: 24 750 spheres, 2 x 30 x 90 cells,
# dt 2e-5 s) run three ways one after the other on one rank, the same particles, cells and steps:
#   coupled  - as the case is (four-way, volume-filtered, Gidaspow drag; fluid_force_update
#              "auto", the default: a particle with slow drag holds the water's forces over the
#              fluid step's DEM sub-steps, one with stiff drag is evaluated at every sub-step);
#   every    - the same with particles.fluid_force_update = "dem_step" (every particle's forces
#              evaluated at every DEM sub-step);
#   held     - the same with particles.fluid_force_update = "fluid_step" (the water's forces
#              evaluated once per fluid step and held over its DEM sub-steps);
#   side     - the air solved and the particles stepped in the same run, not coupled
#              (coupling = "none": what the fluid and the DEM cost side by side);
#   dem      - the particles alone (fluid.solve = false), the DEM-only particle-step.
# Prints per run the particle-steps per wall second, the fluid step's time (the phases of
# advance(), rank 0) per step, and the bytes per particle, then the ratios coupled / dem
# (particle-step), every / dem, held / dem, and coupled / side (fluid step). Usage: bench/coupled_cost/run.sh BUILD_DIR [END]
set -euo pipefail
BUILD=${1:?build folder}; END=${2:-0.02}
SRC=$(cd "$(dirname "$0")/../.." && pwd)
CASE=$SRC/cases/fluidized_bed/case.toml
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
echo "date: $(date -u +%Y-%m-%dT%H:%MZ)  host: $(nproc) cores, load: $(cut -d' ' -f1-3 /proc/loadavg)"
common=(--set time.end="$END" --set output.snapshot_interval=0 --set output.plots=false -q)
uncoupled=(--set particles.coupling=none --set particles.volume_filtered=false)
"$BUILD/turbid" run "$CASE" "${common[@]}" -o "$W/coupled"
"$BUILD/turbid" run "$CASE" "${common[@]}" --set particles.fluid_force_update=dem_step -o "$W/every"
"$BUILD/turbid" run "$CASE" "${common[@]}" --set particles.fluid_force_update=fluid_step -o "$W/held"
"$BUILD/turbid" run "$CASE" "${common[@]}" "${uncoupled[@]}" -o "$W/side"
"$BUILD/turbid" run "$CASE" "${common[@]}" "${uncoupled[@]}" --set fluid.solve=false --set time.dt=0 -o "$W/dem"
python3 - "$W" <<'PY'
import json, sys
w = sys.argv[1]
r = {k: json.load(open(f"{w}/{k}/summary.json")) for k in ("coupled", "every", "held", "side", "dem")}
for k, s in r.items():
    p = s["particles"]
    fluid = sum(s.get("step_phase_seconds", {}).values()) / max(s["steps"], 1) if s["fluid_solved"] else 0.0
    mem = p["bytes_per_particle_storage"] + p["bytes_per_particle_lists"] + p["bytes_per_particle_history"]
    print(f"{k:8s} particles={p['particles']} dem_steps={p['dem_steps']} wall_s={s['wall_seconds']:.1f} "
          f"Mps_per_s={p['particle_steps_per_second']/1e6:.3f} fluid_ms_per_step={1e3*fluid:.3f} bytes_per_particle={mem:.0f}")
c, d, e, h = (r[k]["particles"]["particle_steps_per_second"] for k in ("coupled", "dem", "every", "held"))
fc = sum(r["coupled"]["step_phase_seconds"].values()) / r["coupled"]["steps"]
fs = sum(r["side"]["step_phase_seconds"].values()) / r["side"]["steps"]
print(f"coupled particle-step / DEM-only particle-step: {d / c:.2f}x the cost ({d / e:.2f}x with every particle at "
      f"every sub-step, {d / h:.2f}x with the forces held); "
      f"fluid step coupled / uncoupled: {fc / fs:.2f}x")
PY
