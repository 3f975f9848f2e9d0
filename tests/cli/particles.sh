# Particles inside a flow case ([particles], coupling "none"): the run folder has particles.pvd
# beside fields.pvd at the same times, particle columns in timeseries.csv and a particle block in
# summary.json; particles that cross an outflow face are removed and counted (injected = in the
# domain + removed, per face and by mass); a restart is bit-identical on 1 and 2 ranks (fields
# and particles, contact history included); input that does not fit is refused with exit 2 and
# nothing written.
source "$(dirname "$0")/common.inc"
cd "$WORK"
cat > box.toml <<'TOML'
[domain]
length = [0.04, 0.03, 0.02]
[grid]
cells = [16, 12, 8]
[time]
end = 0.05
[les]
model = "none"
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
[output]
interval = 0.005
snapshot_interval = 0.01
plots = false
[particles]
[[particles.materials]]
name = "glass"
density = 2500.0
youngs_modulus = 5e6
[particles.wall_material]
youngs_modulus = 5e6
[[particles.injection]]
name = "layer"
max = [0.04, 0.012, 0.02]
velocity = [0.3, 0.0, 0.1]
count = 150
distribution = "uniform"
d_min = 1.6e-3
d_max = 2.4e-3
[[particles.injection]]
name = "rain"
min = [0.0, 0.02, 0.0]
velocity = [-0.3, -0.2, -0.1]
number_rate = 4000.0
interval = 0.005
diameter = 2e-3
TOML

"$TURBID" run box.toml -q --output one >/dev/null 2>err1 && pass "flow case with particles runs" || { fail "run"; cat err1; }
n_fields=$(grep -c "<DataSet" one/fields.pvd)
n_particles=$(grep -c "<DataSet" one/particles.pvd)
[ "$n_fields" -ge 5 ] && [ "$n_fields" = "$n_particles" ] && pass "particles.pvd has the $n_fields snapshots of fields.pvd" \
  || fail "snapshots: fields $n_fields, particles $n_particles"
/usr/bin/python3 - one <<'PY' && pass "at the same times" || fail "particle and field snapshot times differ"
import re, sys
t = [[float(v) for v in re.findall(r'timestep="([^"]*)"', open(sys.argv[1] + f).read())] for f in ("/fields.pvd", "/particles.pvd")]
assert len(t[0]) == len(t[1]) and all(abs(a - b) <= 1e-6 * max(b, 1e-30) for a, b in zip(*t)), t
PY
/usr/bin/python3 - one <<'PY' && pass "timeseries and summary count the particles" || fail "particle columns or summary"
import csv, json, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(d + "/timeseries.csv")))
s = json.load(open(d + "/summary.json"))["particles"]
assert s["coupling"] == "none", s
n = [int(float(r["particles"])) for r in rows]
assert n[0] >= 150 and n[-1] == s["particles"] and s["particles"] > 150, (n[0], n[-1], s)  # the rain adds
assert s["injected"] == s["particles"] + s["removed"], s
assert all(float(r["particle_kinetic_energy"]) > 0 for r in rows)
times = [float(r["time"]) for r in rows]
assert len(times) == len(set(times)), "a time twice"
PY

# Outflow: the same box with x open at x_hi (outflow) and a wall at x_lo; the particles drift
# towards +x and leave through x_hi, none through another face.
sed -e 's/x_lo = { type = "periodic" }/x_lo = { type = "wall" }/' \
    -e 's/x_hi = { type = "periodic" }/x_hi = { type = "outflow" }/' box.toml > out.toml
sed -i -e 's/velocity = \[-0.3, -0.2, -0.1\]/velocity = [0.3, -0.2, 0.0]/' out.toml
"$TURBID" run out.toml -q --set time.end=0.15 --output outflow >/dev/null 2>errout && pass "outflow case runs" || { fail "outflow run"; cat errout; }
/usr/bin/python3 - outflow <<'PY' && pass "particles leaving through the outflow are removed and counted" || fail "outflow count"
import csv, json, sys
d = sys.argv[1]
s = json.load(open(d + "/summary.json"))["particles"]
f = s["removed_by_face"]
assert s["removed"] > 20 and f["x_hi"] == s["removed"], s
assert s["injected"] == s["particles"] + s["removed"], s
rows = list(csv.DictReader(open(d + "/timeseries.csv")))
m = float(rows[-1]["particle_mass_removed"])
# glass, 1.6-2.4 mm: between the mass of that many of the smallest and of the largest
import math
lo, hi = [s["removed"] * 2500 * math.pi / 6 * dd ** 3 for dd in (1.6e-3, 2.4e-3)]
assert lo < m < hi and abs(m - s["removed_mass"]) <= 1e-9 * m, (m, s["removed_mass"], lo, hi)
PY

# Issue 29, item 12: an injector that stops before it starts, a particle larger than the domain.
expect_status 2 "an injector stopping before its start is refused" -- "$TURBID" check box.toml \
  --set particles.injection.1.start=0.2 --set particles.injection.1.stop=0.1
expect_in_stderr "particles.injection[1].stop"
expect_status 2 "a particle larger than the domain is refused" -- "$TURBID" check box.toml \
  --set particles.injection.1.diameter=0.05
expect_in_stderr "larger than the domain"
# An insertion that cannot fit is an input error with nothing written (issue 29, item 11).
expect_status 2 "an injection that does not fit is refused" -- "$TURBID" run box.toml -q --output nofit \
  --set particles.injection.0.count=100000
expect_in_stderr "particles fit without overlap"
[ ! -e nofit ] && pass "nothing written" || fail "nofit was created"

# boundary.x_hi.particles = "wall": the outflow keeps the particles in (a distributor or a screen).
"$TURBID" run out.toml -q --set time.end=0.15 --set boundary.x_hi.particles=wall --output screen >/dev/null 2>errs \
  || { fail "screen run"; cat errs; }
/usr/bin/python3 - screen <<'PY' && pass "an outflow with particles = wall removes none" || fail "screen removed particles"
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))["particles"]
assert s["removed"] == 0 and s["wall_contacts"] >= 0 and s["particles"] == s["injected"], s
PY
expect_status 2 "particles on a periodic face are refused" -- "$TURBID" check box.toml --set boundary.z_lo.particles=wall
expect_in_stderr "boundary.z_lo.particles"
expect_status 2 "domain.vertical = x with a slope is refused" -- "$TURBID" check box.toml --set domain.vertical=x \
  --set domain.slope=0.1
expect_in_stderr "key 'domain.vertical'"
expect_status 2 "domain.vertical = x with scalars is refused" -- "$TURBID" check "$SRC/cases/lock_exchange/case.toml" \
  --set domain.vertical=x
expect_in_stderr "key 'domain.vertical'"

# Restart identity with particles (contacts open, injection under way at the split).
for np in 1 2; do restart_identity $np 40 box.toml -q --set time.end=1 --set output.snapshot_interval=0; done

# Particles alone (fluid.solve = false): the same box without water; DEM steps, no fields, the
# particle columns and speed; restarts bit for bit on 1 and 2 ranks.
"$TURBID" run box.toml -q --set fluid.solve=false --set time.end=0.05 --output alone >/dev/null 2>erralone \
  && pass "a particle-only case runs" || { fail "particle-only run"; cat erralone; }
/usr/bin/python3 - alone <<'PY' && pass "a particle-only run writes particles, no fields" || fail "particle-only output"
import csv, json, os, sys
d = sys.argv[1]
j = json.load(open(d + "/summary.json"))
s = j["particles"]
assert j["fluid_solved"] is False and "cells" not in j, j
assert j["steps"] == s["dem_steps"] and s["dem_steps"] >= 0.05 / s["dem_dt"] - 1, (j["steps"], s)
assert s["particle_steps_per_second"] > 0 and s["contacts"] > 0, s
assert os.path.exists(d + "/particles.pvd") and not os.path.exists(d + "/fields.pvd")
assert not os.path.exists(d + "/samples")
rows = list(csv.DictReader(open(d + "/timeseries.csv")))
assert "kinetic_energy" not in rows[0] and "particle_rotational_energy" in rows[0], rows[0].keys()
assert abs(float(rows[-1]["time"]) - 0.05) < s["dem_dt"], rows[-1]["time"]
assert int(float(rows[-1]["particles_injected"])) == s["injected"], (rows[-1], s)
PY
expect_status 2 "particles alone cannot be coupled" -- "$TURBID" check box.toml --set fluid.solve=false \
  --set particles.coupling=one_way
expect_in_stderr "key 'particles.coupling'"
mkdir -p alone_restart && pushd alone_restart >/dev/null
for np in 1 2; do restart_identity $np 2000 ../box.toml -q --set fluid.solve=false --set time.end=1 \
  --set output.snapshot_interval=0; done
popd >/dev/null

# A 2-rank checkpoint with particles continues on 1 rank: the particles are redistributed with
# their contacts and forces. One fluid step (about 260 DEM steps) later it matches the 2-rank run
# that never stopped: the same particles and counts exactly, the kinetic energy to 1e-9 (the
# contact forces are summed in another order; measured: equal to the 12 printed digits). Lost
# contact history, or forces re-evaluated at the restart, give 1e-6 and more.
P=(-q --set time.end=1 --set output.snapshot_interval=0)
$MPIEXEC -n 2 "$TURBID" run box.toml "${P[@]}" --set time.max_steps=21 --output p21 >/dev/null 2>&1 || fail "2-rank run, 21 steps"
$MPIEXEC -n 2 "$TURBID" run box.toml "${P[@]}" --set time.max_steps=20 --output p2 >/dev/null 2>&1 || fail "2-rank run, 20 steps"
"$TURBID" run --restart p2 -q --set time.max_steps=21 >/dev/null 2>errp1 && pass "a 2-rank particle checkpoint continues on 1 rank" \
  || { fail "restart on 1 rank"; cat errp1; }
/usr/bin/python3 - p21 p2 <<'PY' && pass "and matches the 2-rank run" || fail "1-rank continuation differs"
import json, sys
a, b = (json.load(open(d + "/summary.json")) for d in sys.argv[1:3])
pa, pb = a["particles"], b["particles"]
assert a["steps"] == b["steps"] == 21 and b["ranks"] == 1, (a["steps"], b["steps"], b["ranks"])
for k in ("particles", "injected", "removed", "unplaced", "contacts", "wall_contacts"):
    assert pa[k] == pb[k], (k, pa[k], pb[k])
rel = abs(pa["kinetic_energy"] - pb["kinetic_energy"]) / pa["kinetic_energy"]
print(f"  kinetic energy relative difference {rel:.2e}")
assert rel < 1e-9, rel
PY

# Injection at an inflow patch (mode = "inflow"): particles enter through the patch of x_lo at
# its inflow speed, ride the stream and leave through the outflow at x_hi, all counted there;
# none is lost elsewhere; the run continues from its stored configuration bit for bit.
cat > inflow.toml <<'TOML'
[domain]
length = [0.04, 0.02, 0.01]
[grid]
cells = [16, 8, 4]
[time]
end = 0.8
[les]
model = "none"
[boundary]
x_lo = { type = "wall", patch = [{ type = "inflow", y = [0.005, 0.015], velocity = 0.1 }] }
x_hi = { type = "outflow" }
y_lo = { type = "wall" }
y_hi = { type = "wall" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
[initial]
velocity = [0.0, 0.0, 0.0]
[output]
interval = 0.05
plots = false
[particles]
coupling = "one_way"
[[particles.materials]]
density = 1050.0
youngs_modulus = 5e6
[[particles.injection]]
mode = "inflow"
face = "x_lo"
number_rate = 500.0
interval = 0.01
diameter = 1e-3
TOML
"$TURBID" run inflow.toml -q --output inflow >/dev/null 2>&1 || fail "inflow injection run"
/usr/bin/python3 - inflow <<'PY' && pass "inflow particles enter at x_lo and leave through x_hi" || fail "inflow injection counts"
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))["particles"]
f = s["removed_by_face"]
# (51 leave by 0.8 s: the jet from the patch slows as it spreads over the channel's height)
assert s["injected"] == 400 and s["removed"] == f["x_hi"] > 25 and s["particles"] + s["removed"] == s["injected"], s
PY
"$TURBID" run inflow.toml -q --set time.max_steps=30 --output in_half >/dev/null 2>&1 || fail "inflow half"
"$TURBID" run --restart in_half -q --set time.max_steps=60 >/dev/null 2>&1 || fail "inflow restart"
"$TURBID" run inflow.toml -q --set time.max_steps=60 --output in_whole >/dev/null 2>&1 || fail "inflow whole"
cmp -s in_half/checkpoint/particles_0000.bin in_whole/checkpoint/particles_0000.bin && pass "inflow run restarts bit for bit" \
  || fail "inflow restart differs"
expect_status 2 "an inflow injector on a face without an inflow patch is refused" -- "$TURBID" check inflow.toml \
  --set particles.injection.0.face=y_hi
expect_in_stderr "particles.injection[0].face"

# ParaView output of a coupled run: the particles carry the fluid velocity at them, the slip,
# the drag force and the particle Reynolds number; the grid the particle volume fraction and (two
# way) the particles' force on the water.
"$TURBID" run "$SRC/cases/settling_sphere/case.toml" -q --set particles.coupling=two_way --set time.end=0.005 \
  --set output.snapshot_interval=0.0025 --set output.plots=false --output coupled >/dev/null 2>&1 || fail "two-way run"
missing=""
for a in fluid_velocity slip_velocity drag_force reynolds; do grep -aq "Name=\"$a\"" coupled/particles/snap_00002_r0.vtp || missing="$missing $a"; done
for a in particle_volume_fraction particle_force; do grep -aq "Name=\"$a\"" coupled/fields/*00002*.vtr || missing="$missing $a"; done
[ -z "$missing" ] && pass "coupled snapshots have the particle and grid coupling fields" || fail "snapshot arrays missing:$missing"

# Bad input: a clear error naming the key, exit 2, no run folder.
expect_status 2 "an injector outside the domain is refused" -- "$TURBID" run box.toml --set 'particles.injection.0.max=[0.05,0.012,0.02]' --output bad1
expect_in_stderr "particles.injection[0].min"
[ ! -e bad1 ] && pass "nothing written" || fail "bad1 was created"
expect_status 2 "a coupling the code does not have is refused" -- "$TURBID" check box.toml --set particles.coupling=six_way
expect_in_stderr "particles.coupling"
expect_status 2 "volume-filtered equations without two-way coupling are refused" -- "$TURBID" check box.toml \
  --set particles.volume_filtered=true --set particles.coupling=one_way
expect_in_stderr "key 'particles.volume_filtered'"
expect_status 2 "a process grid too fine for the particles' halo is refused" -- \
  $MPIEXEC -n 2 "$TURBID" run box.toml --set 'domain.length=[0.004,0.03,0.02]' --set 'grid.ranks=[2,1]' \
  --set 'particles.injection.0.max=[0.004,0.012,0.02]' --set 'particles.injection.1.max=[0.004,0.03,0.02]' \
  --set particles.injection.0.count=5 --output bad2
expect_in_stderr "grid.ranks"
[ ! -e bad2 ] && pass "nothing written" || fail "bad2 was created"
expect_status 2 "two-way particles larger than a cell are refused" -- "$TURBID" check "$SRC/cases/settling_sphere/case.toml" \
  --set particles.coupling=two_way --set particles.injection.0.diameter=2e-3
expect_in_stderr "particles.injection[0].diameter"
expect_in_stderr "larger than the smallest cell"
sed 's/^\[particles\]/[dem]/; s/particles\./dem./' box.toml > dem_in_flow.toml
expect_status 2 "a [dem] table in a flow case is refused" -- "$TURBID" check dem_in_flow.toml
expect_in_stderr "[particles]"
# A restart of a case with particles from a checkpoint without them (and the other way) is refused.
sed '/^\[particles\]/,$d' box.toml > noparticles.toml
"$TURBID" run noparticles.toml -q --set time.max_steps=5 --output nop >/dev/null 2>&1 || fail "run without particles"
expect_status 2 "a restart that adds particles is refused" -- "$TURBID" run box.toml -q --set time.max_steps=10 --restart nop/checkpoint
expect_in_stderr "key 'particles."
expect_status 2 "also with --allow-changes (the checkpoint has none)" -- "$TURBID" run box.toml -q --set time.max_steps=10 \
  --restart nop/checkpoint --allow-changes
expect_in_stderr "holds no particles"
finish
