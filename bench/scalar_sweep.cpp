// The transport sweep of the scalars alone (flow/scalar_transport.cpp): one RK stage of every
// scalar of a case, timed per scalar, and the ghost fill that follows it (apply_scalar_bc, the
// full fill: the step skips its x exchange when one rank spans a periodic x and the sweep writes
// those ghosts, which this benchmark's sweep does not).
// Each sweep starts from cold caches (a 128 MB read before it), as in a step, where the rest of
// the step evicts the fields; without it a large last-level cache held most of a class's arrays
// from one repetition to the next (1.6-1.7 ms against 1.9-2.1 at 80 x 75 x 80 on 2026-12-15).
// With WARM=1 in the environment the flush is skipped, which times the kernel with its data in
// cache (a mesh small enough for L1/L2 gives the kernel's arithmetic rate alone).
// Prints the best of REPS repetitions (the machine is shared) in ms per stage and ns per cell,
// which is how the kernel is tuned apart from the rest of the step (bench/sediment_classes.sh
// measures the whole step).
//   [WARM=1] bench_scalar_sweep CASE.toml [REPS]
// (CASE e.g. DIR/case8.toml from `KEEP=DIR bash bench/sediment_classes.sh build 80 75 80`)
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "solver/simulation.hpp"
#include "core/config_reader.hpp"
#include "core/fp_mode.hpp"
#include "core/timer.hpp"

using namespace turbid;

namespace {

void run(const char* path, int reps, bool warm) {
  toml::table doc = toml::parse_file(path);
  Log log;
  log.quiet = true;
  auto sim = make_simulation(parse_config(doc), MPI_COMM_WORLD, log);
  for (int s = 0; s < 3; ++s) advance(*sim, 1e-4);  // SGS fields, diffusivity and stage sums set
  SedimentModel& sed = sim->sediment;
  const SgsDiffusivity sgs = scalar_sgs_diffusivity(*sim);
  const std::size_t ns = sim->st.c.size();
  const double cells = double(sim->ext.nx) * sim->ext.ny * sim->ext.nz;
  std::printf("%zu scalars, %.0f cells on this rank\n%-8s %14s %12s %16s\n", ns, cells, "scalar", "ms per stage",
              "ns per cell", "ghost fill, ms");
  std::vector<double> best(ns, 1e300), best_bc(ns, 1e300);
  std::vector<double> flush(std::size_t(16) << 20, 1.0);
  double sink = 0.0;
  for (int r = 0; r < reps; ++r)
    for (std::size_t s = 0; s < ns; ++s) {
      if (!warm)
        for (std::size_t q = 0; q < flush.size(); q += 8) sink += flush[q];
      // (in place, as the step's second and third stages; each repetition advances c by a stage)
      Field& c = sim->st.c[s];
      const ScalarSweepItem it{&sim->scalars[s], int(s), &c, &sim->c0[s], &c, bed_exchange(sed, int(s)), false,
                               false, sgs.scale};
      WallTimer t;
      scalar_stage(sim->grid, sim->ext, sim->bnd, sim->st.u, sim->st.v, sim->st.w, *sgs.field, it,
                   StageUpdate{0.75, 0.25, 1e-4});
      best[s] = std::min(best[s], t.seconds());
      WallTimer tb;
      apply_scalar_bc(sim->bnd, sim->decomp, c, int(s));
      best_bc[s] = std::min(best_bc[s], tb.seconds());
    }
  if (sink == 0.0) std::printf("-\n");
  double sum = 0.0, sum_bc = 0.0;
  for (std::size_t s = 0; s < ns; ++s) {
    std::printf("%-8s %14.3f %12.2f %16.3f\n", sim->cfg.scalars[s].name.c_str(), 1e3 * best[s], 1e9 * best[s] / cells,
                1e3 * best_bc[s]);
    sum += best[s];
    sum_bc += best_bc[s];
  }
  std::printf("%-8s %14.3f %12.2f %16.3f\n", "mean", 1e3 * sum / double(ns), 1e9 * sum / double(ns) / cells,
              1e3 * sum_bc / double(ns));
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  turbid::flush_subnormals_to_zero();  // as turbid does (core/fp_mode.hpp)
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_scalar_sweep CASE.toml [REPS]\n");
    MPI_Finalize();
    return 2;
  }
  run(argv[1], argc > 2 ? std::atoi(argv[2]) : 5, std::getenv("WARM") != nullptr);
  MPI_Finalize();
  return 0;
}
