#pragma once
// Helpers of the 1-rank-vs-2-rank tests: gather a field to a global array, compare two arrays.
#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/simulation.hpp"

namespace turbid::testing {

// Gathers the interior of a field to a global array on every rank.
inline std::vector<double> gather(const Simulation& sim, const Field& f) {
  const Grid& g = sim.grid;
  const Decomp& d = sim.decomp;
  std::vector<double> local(std::size_t(g.nx) * g.ny * g.nz, 0.0), global(local.size(), 0.0);
  for (int k = 0; k < d.nzl; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < d.nxl; ++i)
        local[(std::size_t(d.k0 + k) * g.ny + j) * g.nx + d.i0 + i] = f(i, j, k);
  MPI_Allreduce(local.data(), global.data(), int(local.size()), MPI_DOUBLE, MPI_SUM, d.comm);
  return global;
}

// max |a - b| / max |a| (or the absolute difference when a is zero).
inline double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0, s = 0.0;
  for (size_t q = 0; q < a.size(); ++q) {
    d = std::max(d, std::abs(a[q] - b[q]));
    s = std::max(s, std::abs(a[q]));
  }
  return s > 0 ? d / s : d;
}

}  // namespace turbid::testing
