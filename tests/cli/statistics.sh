# Time statistics ([statistics], diagnostics/statistics.hpp) on a small periodic channel:
#  - a run stopped and continued from its checkpoint gives the statistics of the run that never
#    stopped, bit for bit on the same rank count (checkpoint files with the accumulators, the
#    profiles CSV and summary.json's statistics entry identical), on 1 and 2 ranks;
#  - 1 and 2 ranks agree to round-off (1e-9 relative in every profile column, r.m.s. included);
#  - the sampling window and interval: the count of samples follows start and interval;
#  - bad input: a window starting at or after time.end, a station outside the domain, stations
#    on a periodic x, statistics in a particle-only case: exit 2 naming the key and the allowed
#    range, nothing written.
source "$(dirname "$0")/common.inc"
CASE=$SRC/bench/channel/case.toml
COMMON=(--set grid.cells=[16,12,16] --set output.plots=false -q --set statistics.start=0.0)
cd "$WORK"
for np in 1 2; do
  restart_identity $np 20 "$CASE" "${COMMON[@]}"
  same=1
  for f in straight$np/checkpoint/statistics_*.bin; do
    [ -e "$f" ] || same=0
    cmp -s "$f" "split$np/checkpoint/$(basename "$f")" || same=0
  done
  [ $same = 1 ] && pass "statistics in the checkpoint identical after a restart ($np rank(s))" || fail "statistics checkpoint differs ($np rank(s))"
  cmp -s straight$np/statistics/profiles_final.csv split$np/statistics/profiles_final.csv &&
    pass "profiles_final.csv of the continued run is the straight run's ($np rank(s))" ||
    fail "profiles differ after a restart ($np rank(s))"
  a=$(json straight$np/summary.json statistics) b=$(json split$np/summary.json statistics)
  [ "$a" = "$b" ] && pass "summary statistics entry identical: $a" || fail "summary statistics differ: $a / $b"
done
[ -e straight1/statistics/fields_final.pvtr ] && [ -e straight2/statistics/fields_final_r0001.vtr ] &&
  pass "statistics fields written for ParaView" || fail "no statistics fields"

/usr/bin/python3 - straight1 straight2 <<'PY' && pass "1 and 2 ranks agree to round-off" || fail "1 and 2 ranks differ"
import csv, sys
def rows(d):
    return [r for r in csv.DictReader(l for l in open(d + "/statistics/profiles_final.csv") if not l.startswith("#"))]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
assert len(a) == len(b) == 12, (len(a), len(b))
# Each column relative to its largest value, at least 1e-9 (v_mean is round-off, 3e-19 m/s).
worst = 0.0
for k in a[0]:
    scale = max(max(abs(float(r[k])) for r in a + b), 1e-9)
    worst = max(worst, max(abs(float(ra[k]) - float(rb[k])) for ra, rb in zip(a, b)) / scale)
u_rms = max(float(r["u_rms"]) for r in a)
print(f"  largest relative difference {worst:.2e}; largest u_rms {u_rms:.3e} m/s")
assert worst < 1e-9 and u_rms > 0
PY

# Window and interval: 20 steps from t = 0, every step, is 20 samples; from a start within the
# run every interval, one sample at each sample time reached.
n=$(/usr/bin/python3 -c "import json; print(json.load(open('straight1/summary.json'))['statistics']['samples'])")
[ "$n" = 20 ] && pass "every step: 20 samples in 20 steps" || fail "every step: $n samples in 20 steps"
"$TURBID" run "$CASE" "${COMMON[@]}" --set time.max_steps=1000 --set time.end=12 --set time.dt=0.2 \
  --set statistics.start=4 --set statistics.interval=0.8 --output window >/dev/null 2>&1 || fail "windowed run"
/usr/bin/python3 - window <<'PY' && pass "start 4 s, interval 0.8 s, to 12 s: samples at 4, 4.8, ..., 12" || fail "windowed samples"
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))["statistics"]
print("  ", s)
assert s["samples"] == 11 and abs(s["first_sample_time"] - 4) < 1e-9 and abs(s["last_sample_time"] - 12) < 1e-9
PY

# Bad input.
expect_status 2 "a window that starts at time.end" -- "$TURBID" run "$CASE" "${COMMON[@]}" --set statistics.start=1000 --output bad1
expect_in_stderr "statistics.start"
expect_in_stderr "[0, 1000)"
[ ! -e bad1 ] && pass "nothing written" || fail "output folder created despite bad input"
WALLED=(--set boundary.x_lo.type=wall --set boundary.x_hi.type=wall)
expect_status 2 "a station outside the domain" -- "$TURBID" run "$CASE" "${COMMON[@]}" "${WALLED[@]}" \
  --set "statistics.stations=[0.1,0.7]" --output bad2
expect_in_stderr "statistics.stations"
expect_in_stderr "[0, 0.6]"
[ ! -e bad2 ] && pass "nothing written" || fail "output folder created despite bad input"
expect_status 2 "stations on a periodic x" -- "$TURBID" check "$CASE" --set statistics.start=0 --set "statistics.stations=[0.1]"
expect_in_stderr "statistics.stations"
expect_status 2 "statistics in a particle-only case" -- "$TURBID" check "$SRC/cases/dem_settle_box/case.toml" --set statistics.start=0
expect_in_stderr "key 'statistics'"
finish
