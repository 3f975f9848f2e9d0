#!/usr/bin/env bash
# Side-by-side DEM benchmark: LIGGGHTS (Debian's liggghts) and turbid on the same settling case,
# one after the other on the same machine. Usage:
#   bench/dem_settle/run.sh BUILD_DIR [N] [STEPS]       (defaults 50000 20000)
# BUILD_DIR holds turbid; case.toml beside this file is a particle-only case (fluid.solve = false).
# Prints one line per run: particles, steps, loop wall seconds, million particle-steps per second
# (wall), and per CPU second of the whole process (user + sys from /usr/bin/time, times the rank
# count), which is less sensitive to other jobs on a shared machine.
set -euo pipefail
BUILD=${1:?build folder}; N=${2:-50000}; STEPS=${3:-20000}
HERE=$(cd "$(dirname "$0")" && pwd)
EXE=$BUILD/turbid
END=$(python3 -c "print($STEPS*1e-5)")
MPIFLAGS="--oversubscribe"; [ "$(id -u)" = 0 ] && MPIFLAGS="$MPIFLAGS --allow-run-as-root"
W=$(mktemp -d)
echo "date: $(date -u +%Y-%m-%dT%H:%MZ)  host: $(nproc) cores, load: $(cut -d' ' -f1-3 /proc/loadavg)"
if command -v liggghts >/dev/null; then
  (cd "$W" && /usr/bin/time -f "%e %U %S" -o time_lig liggghts -var N "$N" -var STEPS "$STEPS" -in "$HERE/in.settle" > log 2>&1)
  python3 - "$N" "$STEPS" "$W/log" "$W/time_lig" <<'PY'
import re, sys
n, steps = map(int, sys.argv[1:3])
t = float(re.findall(r'Loop time of ([0-9.]+) on 1 procs for %d steps' % steps, open(sys.argv[3]).read())[-1])
e, u, s = map(float, open(sys.argv[4]).read().split()[-3:])
print(f"liggghts ranks=1 particles={n} steps={steps} loop_s={t:.1f} Mps_per_s={n*steps/t/1e6:.2f} "
      f"cpu_s={u+s:.1f} Mps_per_cpu_s={n*steps/(u+s)/1e6:.2f}")
PY
else
  echo "liggghts not installed (apt-get install liggghts)"
fi
for NP in 1 2; do
  (cd "$W" && /usr/bin/time -f "%e %U %S" -o time_np$NP mpiexec $MPIFLAGS -n $NP "$EXE" run "$HERE/case.toml" -q \
     --set "particles.injection.0.count=$N" --set "time.end=$END" --output "$W/np$NP" > out$NP.txt 2>&1)
  python3 - "$W/np$NP/summary.json" $NP "$W/time_np$NP" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
p = j['particles']
np_ = int(sys.argv[2])
e, u, s = map(float, open(sys.argv[3]).read().split()[-3:])
ps = p['particles'] * p['dem_steps']
print(f"turbid   ranks={np_} particles={int(p['particles'])} steps={int(p['dem_steps'])} loop_s={j['wall_seconds']:.1f} "
      f"Mps_per_s={p['particle_steps_per_second']/1e6:.2f} cpu_s={u+s:.1f} Mps_per_cpu_s={ps/(u+s)/1e6*np_:.2f} "
      f"bytes/particle storage={p['bytes_per_particle_storage']:.0f} lists={p['bytes_per_particle_lists']:.0f} "
      f"history={p['bytes_per_particle_history']:.0f} contacts={int(p['contacts'])} rebuilds={int(p['neighbour_rebuilds'])}")
PY
done
rm -rf "$W"
