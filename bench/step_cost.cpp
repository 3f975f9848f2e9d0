// Wall time of a time step for several cases, measured in one process with the cases taking
// turns (round r: STEPS steps of each case, in an order shuffled each round), so that a machine whose speed
// drifts (a shared VM) disturbs all of them alike. Prints the best per-step time of each case
// and its ratio to the first, and the median over the rounds of the ratio within a round (the
// steadier figure when the machine's speed changes from second to second), then where the time
// of a step goes, per phase of the step (core/phase_times.hpp), in ms per step for each case and
// as the difference from the first case (what the other cases add, phase by phase).
// bench/sediment_classes.sh uses it for the cost per sediment class.
//   bench_step_cost [--rounds R] [--steps N] CASE.toml [CASE.toml ...]
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "solver/simulation.hpp"
#include "core/config_reader.hpp"
#include "core/fp_mode.hpp"
#include "core/timer.hpp"

using namespace turbid;

namespace {

int run(int argc, char** argv) {
  int rounds = 5, steps = 4;
  std::vector<std::string> paths;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--rounds") && a + 1 < argc) rounds = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--steps") && a + 1 < argc) steps = std::atoi(argv[++a]);
    else paths.emplace_back(argv[a]);
  }
  if (paths.empty() || rounds < 1 || steps < 1) {
    std::fprintf(stderr, "usage: bench_step_cost [--rounds R] [--steps N] CASE.toml [CASE.toml ...]\n");
    return 2;
  }
  Log log;
  log.quiet = true;
  std::vector<std::unique_ptr<Simulation>> sims;
  for (const std::string& p : paths) {
    toml::table doc = toml::parse_file(p);
    sims.push_back(make_simulation(parse_config(doc), MPI_COMM_WORLD, log));
    for (int s = 0; s < 2; ++s) advance(*sims.back(), stable_dt(*sims.back()));  // first touch of every array
    sims.back()->phase_times.clear();
  }
  std::vector<double> best(sims.size(), 1e300);
  std::vector<std::vector<double>> ratio(sims.size());
  std::vector<std::size_t> order(sims.size());
  for (std::size_t c = 0; c < order.size(); ++c) order[c] = c;
  std::mt19937 shuffle_rng(12345);
  for (int r = 0; r < rounds; ++r) {
    std::vector<double> this_round(sims.size());
    // The order is shuffled from round to round (the same on every rank): what the case before
    // leaves in the caches, or the machine's speed at a round's start, falls on every case alike.
    // (A rotation would keep each case's predecessor, and what it leaves in the caches.)
    std::shuffle(order.begin(), order.end(), shuffle_rng);
    for (const std::size_t c : order) {
      MPI_Barrier(MPI_COMM_WORLD);
      WallTimer t;
      for (int s = 0; s < steps; ++s) advance(*sims[c], stable_dt(*sims[c]));
      double sec = t.seconds();
      MPI_Allreduce(MPI_IN_PLACE, &sec, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
      best[c] = std::min(best[c], sec / steps);
      this_round[c] = sec / steps;
    }
    for (std::size_t c = 0; c < sims.size(); ++c) ratio[c].push_back(this_round[c] / this_round[0]);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) {
    std::printf("%-40s %8s %12s %10s %14s\n", "case", "scalars", "s per step", "vs first", "median ratio");
    for (std::size_t c = 0; c < sims.size(); ++c)
      std::printf("%-40s %8zu %12.5f %10.3f %14.3f\n", paths[c].c_str(), sims[c]->st.c.size(), best[c], best[c] / best[0],
                  median(ratio[c]));
    const double per = 1e3 / (double(rounds) * steps);  // s summed over the rounds -> ms per step
    std::printf("\nms per step by phase (summed over the rounds; the differences are from the first case)\n%-20s",
                "phase");
    for (std::size_t c = 0; c < sims.size(); ++c) std::printf(" %9s%-3zu", "case ", c + 1);
    for (std::size_t c = 1; c < sims.size(); ++c) std::printf(" %8s%-3zu", "diff ", c + 1);
    std::printf("\n");
    for (std::size_t p = 0; p <= kPhaseNames.size(); ++p) {
      auto value = [&](std::size_t c) {
        return per * (p < kPhaseNames.size() ? sims[c]->phase_times.seconds[p] : sims[c]->phase_times.total());
      };
      std::printf("%-20s", p < kPhaseNames.size() ? kPhaseNames[p] : "total");
      for (std::size_t c = 0; c < sims.size(); ++c) std::printf(" %12.3f", value(c));
      for (std::size_t c = 1; c < sims.size(); ++c) std::printf(" %+11.3f", value(c) - value(0));
      std::printf("\n");
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  turbid::flush_subnormals_to_zero();  // as turbid does (core/fp_mode.hpp)
  const int status = run(argc, argv);
  MPI_Finalize();
  return status;
}
