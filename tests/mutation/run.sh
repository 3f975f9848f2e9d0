#!/usr/bin/env bash
# Mutation check (not part of CI: it rebuilds the library once per mutant). Applies plausible bugs,
# one at a time, to the key physics places of a copy of the source tree, rebuilds what changed,
# runs the fast tiers (ctest -L 'unit|verification') and prints each mutant with the first test
# that caught it, or "survived". The real tree is never modified: the copy is `git archive` of a
# commit (default HEAD, so uncommitted changes are not in it) in a temporary folder.
#
# Usage: bash tests/mutation/run.sh [-j JOBS] [-c COMMIT] [-f FILE] [-k] [NAME...]
#   -j JOBS   parallel compile jobs (default 1)
#   -c COMMIT the commit to mutate (default HEAD)
#   -f FILE   the mutants of FILE (one a line, as in MUTANTS below; # comments) instead of the list
#   -k        keep the temporary folder (printed at the end)
#   NAME...   only these mutants (default: all)
# A mutant is caught when a test fails or when the tier runs past its time limit (3x the
# unmutated run, at least 5 minutes): a hang is a failure too. "not applied" means the sed
# expression no longer matches the source (the list needs updating); "build failed" that the
# mutant does not compile (neither caught nor survived). The results are in docs/testing.md.
set -u
cd "$(dirname "$0")/../.."
ROOT=$(pwd)
JOBS=1
COMMIT=HEAD
KEEP=0
LIST=
while getopts "j:c:f:k" opt; do
  case $opt in
    j) JOBS=$OPTARG ;;
    c) COMMIT=$OPTARG ;;
    f) LIST=$OPTARG ;;
    k) KEEP=1 ;;
    *) sed -n '2,17p' "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
ONLY=("$@")

# name | file | sed expression (extended regex off; '|' is the separator below, so the
# expressions use '#' as their delimiter) | what the bug is
MUTANTS=(
  "sgs_cs|src/flow/les/sgs.cpp|s#return Smagorinsky{c.cs, #return Smagorinsky{0.9 * c.cs, #|Smagorinsky C_s x 0.9"
  "sgs_cw|src/flow/les/sgs.cpp|s#return Wale{c.cw};#return Wale{0.9 * c.cw};#|WALE C_w x 0.9"
  "van_driest_a_plus|src/flow/les/sgs.cpp|s#const double inv_a = 1.0 / m.a_plus;#const double inv_a = 1.0 / (1.1 * m.a_plus);#|van Driest A+ x 1.1"
  "van_driest_side_walls|src/flow/les/sgs.cpp|s#for (int f : {0, 1, 4, 5}) {#for (int f : {0, 1}) {#|no damping at the z walls"
  "van_driest_top|src/flow/les/sgs.cpp|s#top = c.faces\[3\].type == FaceType::Wall;#top = false;#|no damping at a no-slip top"
  "settling_stokes|src/sediment/settling.hpp|s#/ (18.0 \* fluid.mu)#/ (20.0 * fluid.mu)#|Stokes settling x 0.9"
  "settling_schiller_naumann|src/sediment/settling.cpp|s#3.6 \* std::pow(re, 1.687) - target#3.96 * std::pow(re, 1.687) - target#|Schiller-Naumann terminal state: 0.15 Re^0.687 x 1.1"
  "settling_richardson_zaki|src/sediment/settling.hpp|s#if (re_p <= 0.2) return 4.65;#if (re_p <= 0.2) return 5.1;#|Richardson-Zaki exponent 4.65 -> 5.1 (x 1.1)"
  "hertz_normal|src/particles/contact/pair_force.hpp|s#return {4.0 / 3.0 \* c.e_star \* a \* delta, #return {1.2 * c.e_star * a * delta, #|Hertz force 4/3 -> 1.2 (x 0.9)"
  "mindlin_tangential|src/particles/contact/pair_force.hpp|s#return 8.0 \* c.g_star \* n.sqrt_r_delta;#return 7.2 * c.g_star * n.sqrt_r_delta;#|Mindlin stiffness 8 G* -> 7.2 G* (x 0.9)"
  "contact_damping|src/particles/contact/pair_force.hpp|s#const double fn = nr.f_el + c.damp_n \* sqrt_ms_sn \* vn;#const double fn = nr.f_el + 0.9 * c.damp_n * sqrt_ms_sn * vn;#|normal damping x 0.9"
  "garcia_parker|src/sediment/entrainment.cpp|s#const double az5 = a \* (z2 \* z2 \* z);#const double az5 = 1.1 * a * (z2 * z2 * z);#|Garcia-Parker A x 1.1"
  "buoyancy_step|src/solver/step.cpp|s#buoyancy = {&st.c\[0\], sim.momentum.excess_density_ratio\[0\]};#buoyancy = {\&st.c[0], 0.9 * sim.momentum.excess_density_ratio[0]};#|single-class buoyancy of the step x 0.9"
  "buoyancy_mixture|src/sediment/classes.cpp|s#const std::vector<double> w\[1\] = {excess_density_ratio};#const std::vector<double> w[1] = {std::vector<double>(a.size(), 1.0)};#|mixture buoyancy without the classes' excess density ratios"
  "poisson_eigenvalue|src/flow/line_transform.cpp|s#return -(2.0 - 2.0 \* std::cos(theta)) / (h \* h);#return -(2.0 - 2.0 * std::cos(theta)) / (1.1 * h * h);#|Poisson operator: x and z eigenvalues x 1/1.1"
  "poisson_stretched_y|src/flow/poisson_fft.cpp|s#a_\[j\] = j > 0 ? 1.0 / (g.dyc\[j - 1\] \* g.dyf\[j\]) : 0.0;#a_[j] = j > 0 ? 1.0 / (g.dyc[j] * g.dyf[j]) : 0.0;#|Poisson operator: the lower y coupling with the upper centre distance (wrong on a stretched grid)"
  "outflow_phase_speed|src/flow/outflow.cpp|s#const double cfl = std::min(1.0, uc \* dt / h);#const double cfl = std::min(1.0, 1.25 * uc * dt / h);#|convective outflow phase speed x 1.25"
  "outflow_balance_sign|src/flow/outflow.cpp|s#if (fc.type\[c\] == FaceType::Outflow) ub\[f\]\[c\] += out \* correction;#if (fc.type[c] == FaceType::Outflow) ub[f][c] -= out * correction;#|outflow flux correction with the wrong sign"
  "drag_schiller_naumann|src/coupling/fluid_forces.cpp|s#return re > 0 ? SchillerNaumann::drag_coefficient(re) \* re / 24.0 : 1.0;#return re > 0 ? SchillerNaumann::drag_coefficient(re) * re / 26.4 : 1.0;#|particle drag (Schiller-Naumann) x 1/1.1"
  "drag_ergun|src/coupling/fluid_forces.cpp|s#return 150.0 \* (1.0 - eps) / (18.0 \* eps) + 1.75 \* re / 18.0;#return 165.0 * (1.0 - eps) / (18.0 * eps) + 1.75 * re / 18.0;#|Gidaspow's Ergun branch 150 -> 165"
  "drag_wen_yu|src/coupling/fluid_forces.cpp|s#std::pow(eps, -2.65)#std::pow(eps, -2.4)#|Wen-Yu voidage exponent -2.65 -> -2.4"
  "drag_di_felice|src/coupling/fluid_forces.cpp|s#const double chi = 3.7 - 0.65 \* std::exp#const double chi = 3.7 - 0.715 * std::exp#|Di Felice chi: 0.65 -> 0.715 (x 1.1)"
)
if [ -n "$LIST" ]; then
  mapfile -t MUTANTS < <(grep -v '^[[:space:]]*\(#\|$\)' "$LIST")
fi

TMP=$(mktemp -d /tmp/turbid-mutation.XXXXXX)
cleanup() { if [ $KEEP = 1 ]; then echo "kept $TMP"; else rm -rf "$TMP"; fi; }
trap cleanup EXIT
REV=$(git rev-parse --short=12 "$COMMIT") || exit 2
echo "mutation check of $REV ($(date -u +%Y-%m-%d)), work folder $TMP, -j $JOBS"
mkdir -p "$TMP/src"
git archive "$COMMIT" | tar -x -C "$TMP/src" || exit 2
# Warnings are not errors here: a mutant may leave a variable unused.
cmake -S "$TMP/src" -B "$TMP/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTURBID_WERROR=OFF >"$TMP/cmake.log" 2>&1 \
  || { echo "configure failed:"; tail -20 "$TMP/cmake.log"; exit 2; }
TARGETS=(unit_tests verification_tests)
build() { timeout 3600 ninja -C "$TMP/build" -j "$JOBS" "${TARGETS[@]}" >"$TMP/build.log" 2>&1; }
# run_tier LIMIT: runs the fast tiers, stopping at the first failure; prints the failing test (or
# "timeout in TEST") and returns 1 when a test failed, 0 when all passed.
run_tier() {
  (cd "$TMP/build" && timeout "$1" ctest -L 'unit|verification' -j1 --stop-on-failure >"$TMP/ctest.log" 2>&1)
  local rc=$?
  if [ $rc = 0 ]; then return 0; fi
  if [ $rc = 124 ]; then
    echo "timeout in $(grep -o 'Start *[0-9]*: [^ ]*' "$TMP/ctest.log" | tail -1 | sed 's/Start *[0-9]*: //')"
  else
    local t
    t=$(sed -n '/The following tests FAILED/,$p' "$TMP/ctest.log" | grep -o ' - [^ ]*' | head -1 | sed 's/ - //')
    echo "${t:-ctest exit $rc (see ctest.log)}"
  fi
  return 1
}

echo "building the unmutated tree ..."
build || { echo "the unmutated tree does not build:"; tail -20 "$TMP/build.log"; exit 2; }
t0=$(date +%s)
if failed=$(run_tier 3600); then :; else echo "the unmutated tree fails $failed: fix that first"; exit 2; fi
base=$(($(date +%s) - t0))
LIMIT=$((3 * base > 300 ? 3 * base : 300))
echo "unmutated: all unit and verification tests pass (${base} s); time limit per mutant ${LIMIT} s"

survivors=()
printf '%-26s %-38s %s\n' mutant file result
for m in "${MUTANTS[@]}"; do
  IFS='|' read -r name file expr what <<<"$m"
  if [ ${#ONLY[@]} -gt 0 ] && ! printf '%s\n' "${ONLY[@]}" | grep -qx "$name"; then continue; fi
  src="$TMP/src/$file"
  cp -p "$src" "$TMP/original"
  sed -i "$expr" "$src"
  if cmp -s "$src" "$TMP/original"; then
    result="not applied (the expression matches nothing)"
  elif ! build; then
    result="build failed"
  elif failed=$(run_tier "$LIMIT"); then
    result="survived"
    survivors+=("$name")
  else
    result="caught by $failed"
  fi
  printf '%-26s %-38s %s\n' "$name" "$file" "$result"
  printf '  (%s)\n' "$what"
  cp "$TMP/original" "$src"  # a newer mtime than the mutant: rebuilt with the next one
  touch "$src"
done
build >/dev/null 2>&1 || true
echo "survivors: ${#survivors[@]}${survivors[*]:+ (${survivors[*]})}"
[ ${#survivors[@]} = 0 ]
