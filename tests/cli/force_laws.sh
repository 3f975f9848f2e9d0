# The coupling's force laws at the command line: the keys of the drag, lift and fluid-acceleration
# models are taken and written to the resolved configuration; a law used outside the range it was
# made for is named in a warning (key, value, range) and the case still runs; a particle larger
# than the transfer kernel's cell with a drag that reads the volume fraction (also in one-way
# coupling, which forms the fraction with the same kernel) is refused with exit 2.
source "$(dirname "$0")/common.inc"
SPHERE=$SRC/cases/settling_sphere/case.toml
BED=$SRC/cases/packed_bed/case.toml
cd "$WORK"

expect_status 0 "the force keys are taken" -- "$TURBID" check "$SPHERE" --set particles.drag=beetstra \
  --set particles.lift=saffman_mei --set particles.fluid_acceleration=true
for k in "drag = 'beetstra'" "lift = 'saffman_mei'" "fluid_acceleration = true"; do
  grep -qF "$k" "$WORK/out" && pass "resolved configuration has $k" || fail "resolved configuration lacks $k"
done
if grep -q "warning" "$WORK/err"; then fail "warning for a 100 um sphere"; cat "$WORK/err"; else pass "no warning within the laws' ranges"; fi
expect_status 2 "a lift law the code does not have is refused" -- "$TURBID" check "$SPHERE" --set particles.lift=magnus
expect_in_stderr "key 'particles.lift'"

# Stokes drag for a sphere that settles at Re_p = 5.
expect_status 0 "Stokes drag at Re_p > 1 runs" -- "$TURBID" run "$SPHERE" -q --set particles.drag=stokes \
  --set particles.injection.0.diameter=200e-6 --set time.max_steps=2 --output stokes
expect_in_stderr 'particles.drag = "stokes" holds for particle Reynolds numbers up to 1'
expect_in_stderr "particles.injection[0] (d = 0.0002 m, 2650 kg/m3) settle at Re_p = 4.97"
# A dilute law, and Wen & Yu, with the packed bed's 23 % solids.
expect_status 0 "a dilute drag law in a packed bed is checked" -- "$TURBID" check "$BED" --set particles.drag=schiller_naumann
expect_in_stderr 'particles.drag = "schiller_naumann" is a law for an isolated particle (solid fractions up to 0.05'
expect_in_stderr "particles.injection[0] places a solid fraction of 0.227"
expect_status 0 "Wen & Yu in a packed bed is checked" -- "$TURBID" check "$BED" --set particles.drag=wen_yu
expect_in_stderr 'particles.drag = "wen_yu" is a law for fluid fractions above 0.8'
expect_status 0 "the bed's own Gidaspow drag" -- "$TURBID" check "$BED"
if grep -q "warning" "$WORK/err"; then fail "warning for the packed bed as it is"; cat "$WORK/err"; else pass "no warning for it"; fi
# Saffman-Mei lift for a 1 mm sphere (Re_p = 155).
expect_status 0 "lift beyond Mei's fit is checked" -- "$TURBID" check "$SPHERE" --set particles.lift=saffman_mei \
  --set particles.injection.0.diameter=1e-3
expect_in_stderr 'particles.lift = "saffman_mei" holds for particle Reynolds numbers up to 100'

# A 2 mm sphere in 1 mm cells with a drag that reads the volume fraction, one-way coupled.
expect_status 2 "a particle larger than a cell is refused with a dense drag" -- "$TURBID" run "$SPHERE" \
  --set particles.drag=gidaspow --set particles.injection.0.diameter=2e-3 --output big
expect_in_stderr "key 'particles.injection[0].diameter'"
expect_in_stderr "larger than the smallest cell"
[ ! -e big ] && pass "nothing written" || fail "big was created"
expect_status 0 "with a dilute drag it is not (no transfer to the grid)" -- "$TURBID" check "$SPHERE" \
  --set particles.injection.0.diameter=2e-3
finish
