# The particles' transfer kernel and sub-grid dispersion in a whole run: a two-way case with a
# kernel 2.4 cells wide (particles.kernel_width) and the Langevin dispersion in a Smagorinsky LES
# restarts bit for bit on 1 and 2 ranks (the sub-grid velocity is per-particle state in the
# checkpoint, its random numbers a hash of id and step), also with the water's acceleration on
# the particles (fluid_acceleration: the last step's velocity is in the checkpoint); the kernel lets particles wider than a
# cell in, up to its width, and wider ones are refused with exit 2 naming the injector's key, the
# value and the allowed range; bad dispersion and kernel keys are refused naming the key.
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
model = "smagorinsky"
[initial]
velocity = [0.05, 0.0, 0.0]
perturbation = 0.01
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
[output]
interval = 0.01
snapshot_interval = 0
plots = false
[particles]
coupling = "two_way"
sgs_dispersion = "langevin"
kernel_width = 6e-3
[[particles.materials]]
density = 2500.0
youngs_modulus = 5e6
[[particles.injection]]
min = [0.0, 0.005, 0.0]
max = [0.04, 0.025, 0.02]
velocity = [0.1, 0.0, 0.05]
count = 120
diameter = 1e-3
TOML

# (time.end = 1: the 30 steps run past the stop at 15, and the restart continues from there).
for np in 1 2; do restart_identity $np 30 box.toml -q --set time.end=1; done
# With the water's acceleration on the particles the checkpoint holds the last step's velocity
# (the time part of Du/Dt), so such a restart is bit-identical too.
mkdir -p accel && pushd accel >/dev/null
for np in 1 2; do
  restart_identity $np 30 ../box.toml -q --set particles.fluid_acceleration=true --set time.end=1 --set time.dt=5e-3
done
popd >/dev/null
/usr/bin/python3 - straight1 <<'PY' && pass "the resolved configuration holds the dispersion and kernel keys" || fail "resolved keys"
import sys, tomllib
p = tomllib.load(open(sys.argv[1] + "/config.resolved.toml", "rb"))["particles"]
assert p["sgs_dispersion"] == "langevin" and p["kernel_width"] == 6e-3, p
assert p["sgs_time_scale"] == 0.635 and p["sgs_crossing"] == 1.0, p
PY
# The dispersion acts: the same run without it ends elsewhere.
"$TURBID" run box.toml -q --set time.end=1 --set time.max_steps=30 --set particles.sgs_dispersion=none --output plain >/dev/null 2>&1 \
  || fail "run without dispersion"
cmp -s plain/checkpoint/particles_0000.bin straight1/checkpoint/particles_0000.bin \
  && fail "the Langevin dispersion changed nothing" || pass "the Langevin dispersion moves the particles"

expect_status 0 "a particle wider than a cell fits a wider kernel" -- "$TURBID" check box.toml \
  --set particles.injection.0.diameter=4e-3 --set particles.injection.0.count=20
expect_status 2 "a particle wider than the kernel is refused" -- "$TURBID" check box.toml \
  --set particles.injection.0.diameter=4e-3 --set particles.injection.0.count=20 --set particles.kernel_width=3e-3
expect_in_stderr "particles.injection[0].diameter"
expect_in_stderr "particles.kernel_width = 0.003 m"
expect_in_stderr "diameters <= 0.003 m"
expect_status 2 "without a kernel, a particle wider than a cell is refused" -- "$TURBID" check box.toml \
  --set particles.injection.0.diameter=4e-3 --set particles.injection.0.count=20 --set particles.kernel_width=0
expect_in_stderr "larger than the smallest cell"
expect_status 2 "a negative kernel width is refused" -- "$TURBID" check box.toml --set particles.kernel_width=-1e-3
expect_in_stderr "particles.kernel_width"
expect_status 2 "a kernel wider than the domain is refused" -- "$TURBID" check box.toml --set particles.kernel_width=0.05
expect_in_stderr "particles.kernel_width"
expect_status 2 "sgs_dispersion = true is refused, naming the models" -- "$TURBID" check box.toml \
  --set particles.sgs_dispersion=true
expect_in_stderr "particles.sgs_dispersion"
expect_in_stderr "\"white\""
expect_status 2 "an unknown dispersion model is refused" -- "$TURBID" check box.toml --set particles.sgs_dispersion=brownian
expect_in_stderr "particles.sgs_dispersion"
expect_status 2 "dispersion without coupling is refused" -- "$TURBID" check box.toml --set particles.coupling=none
expect_in_stderr "particles.sgs_dispersion"
expect_status 2 "a zero Lagrangian time-scale constant is refused" -- "$TURBID" check box.toml --set particles.sgs_time_scale=0
expect_in_stderr "particles.sgs_time_scale"
expect_status 2 "a negative crossing-trajectory beta is refused" -- "$TURBID" check box.toml --set particles.sgs_crossing=-1
expect_in_stderr "particles.sgs_crossing"
finish
