# [sediment_inflow]: `turbid check` of a case with one grain-size distribution at its inflow is
# valid and shows the generated Eulerian classes, the patch's excess densities and the particle
# injector; bad input is refused with exit 2 naming the key, a cut outside the range warns.
source "$(dirname "$0")/common.inc"
cd "$WORK"
base() {
  cat <<'TOML'
[domain]
length = [1.0, 0.3, 0.2]
[grid]
cells = [16, 8, 2]
[time]
end = 1.0
[boundary]
x_lo = { type = "wall", patch = [{ type = "inflow", y = [0.0, 0.03], velocity = 0.11 }] }
x_hi = { type = "outflow" }
[sediment_inflow]
excess_density = 0.01
parcel_diameter = 2e-3
TOML
}
{ base; printf 'd63 = 80e-6\nspread = 2.0\nd_min = 2e-6\nd_max = 200e-6\nfine_classes = 3\n'; } > rr.toml
expect_status 0 "check of a Rosin-Rammler sediment inflow" -- "$TURBID" check rr.toml
cp "$WORK/out" rr.out
/usr/bin/python3 - rr.out <<'PY' && pass "the resolved configuration shows the classes, the patch values and the injector" || fail "generated entries"
import sys, tomllib
text = "".join(l for l in open(sys.argv[1]) if not l.startswith("#"))
d = tomllib.loads(text)
names = [s["name"] for s in d["scalars"]]
assert names == ["fine_1", "fine_2", "fine_3"], names
ex = d["boundary"]["x_lo"]["patch"][0]["excess_density"]
assert set(ex) == set(names), ex
inj = d["particles"]["injection"][0]
assert inj["mode"] == "inflow" and inj["distribution"] == "rosin_rammler" and inj["d_min"] == 12e-6, inj
assert inj["mass_rate"] > 0 and d["sediment_inflow"]["generated_classes"] == names, d["sediment_inflow"]
c_total = 0.01 / (2650 / 998.2 - 1)
fine = sum(ex.values()) / (2650 / 998.2 - 1)
assert abs(2650 * fine * 0.006 * 0.11 + inj["mass_rate"] - 2650 * c_total * 0.006 * 0.11) < 1e-15, "mass"
PY
# the resolved configuration checks again to itself (expanded anew, the earlier entries removed)
grep -v '^#' rr.out > resolved.toml
expect_status 0 "the resolved configuration is valid" -- "$TURBID" check resolved.toml
grep -v '^#' "$WORK/out" | cmp -s - resolved.toml && pass "and resolves to itself" || fail "resolved configuration changes on a second check"

{ base; printf 'distribution = "table"\nsizes = [5e-6, 50e-6]\nmass_fractions = [0.5, 0.4]\n'; } > sum.toml
expect_status 2 "mass fractions that do not sum to 1" -- "$TURBID" check sum.toml
expect_in_stderr "sediment_inflow.mass_fractions"
{ base; printf 'd63 = 80e-6\nspread = 2.0\nd_min = 2e-6\nd_max = 200e-6\nfine_classes = 0\n'; } > zero.toml
expect_status 2 "no class below the cut while fines exist" -- "$TURBID" check zero.toml
expect_in_stderr "sediment_inflow.fine_classes"
{ base; printf 'd63 = 80e-6\nspread = 2.0\nd_min = 2e-6\nd_max = 200e-6\nd_cut = 1e-6\n'; } > low.toml
expect_status 0 "a cut below the range" -- "$TURBID" check low.toml
expect_in_stderr "all the sediment is Lagrangian"
grep -q '^\[\[scalars\]\]' "$WORK/out" && fail "classes generated below the range" || pass "no class generated"
{ base; printf 'd63 = 80e-6\nspread = 2.0\nd_min = 2e-6\nd_max = 200e-6\nd_cut = 1e-3\n'; } > high.toml
expect_status 0 "a cut above the range" -- "$TURBID" check high.toml
expect_in_stderr "all the sediment is Eulerian"
grep -q '^\[\[\?particles' "$WORK/out" && fail "an injector generated above the range" || pass "no injector generated"
finish
