#include "app/memory_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/config_reader.hpp"
#include "coupling/particles_setup.hpp"
#include "io/collective.hpp"
#include "parallel/decomp.hpp"
#include "solver/simulation.hpp"

namespace turbid {

namespace {
constexpr double kDoublesPerCell = 18.0, kDoublesPerCellPerScalar = 3.0;
constexpr double kBytesPerRank = 30e6, kBytesPerParticle = 500.0;

// Particles the injectors will have inserted by time.end (fixed counts and number rates; a
// mass rate's count depends on the size distribution and is left out).
double expected_particles(const FlowParticles& p, double t_end) {
  double n = 0.0;
  for (const InjectorSpec& s : p.dem.injectors) {
    if (s.count > 0) n += double(s.count);
    const double span = std::min(s.stop, t_end) - s.start;
    if (s.number_rate > 0 && span > 0) n += s.number_rate * span;
  }
  return n;
}
}  // namespace

std::string format_bytes(double bytes) {
  char b[48];
  std::snprintf(b, sizeof b, "%.3g GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  return b;
}

double estimated_bytes_per_rank(const Config& c, int ranks, const FlowParticles* particles) {
  const Grid g = make_grid(c);
  int px = c.px, pz = c.pz;
  if (!resolve_process_grid(g, ranks, px, pz).empty()) px = ranks, pz = 1;  // refused elsewhere
  const double nxl = std::ceil(double(g.nx) / px), nzl = std::ceil(double(g.nz) / pz);
  const double cells = (nxl + 2 * g.ng) * (g.ny + 2.0 * g.ng) * (nzl + 2.0 * g.ng);
  double bytes = kBytesPerRank + cells * 8.0 * (kDoublesPerCell + kDoublesPerCellPerScalar * double(c.scalars.size()));
  if (particles) bytes += kBytesPerParticle * expected_particles(*particles, c.t_end) / ranks;
  // [statistics]: a mean per quantity (u, v, w, p, nu_t, the scalars, 4 of the particles) and 6
  // co-moments per cell of the block (diagnostics/statistics.hpp), 4 particle fields with ghosts.
  if (c.statistics.enabled)
    bytes += 8.0 * (nxl * g.ny * nzl * (11.0 + double(c.scalars.size()) + (particles ? 4.0 : 0.0)) +
                    (particles ? 4.0 * cells : 0.0));
  return bytes;
}

double available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key, unit;
  double value = 0.0;
  while (in >> key >> value >> unit)
    if (key == "MemAvailable:") return value * (unit == "kB" ? 1024.0 : 1.0);
  return -1.0;
}

void check_memory(const Config& c, const FlowParticles* particles, int ranks, int ranks_on_node) {
  if (!c.check_memory) return;
  const double per_rank = estimated_bytes_per_rank(c, ranks, particles), available = available_memory_bytes();
  if (available < 0 || per_rank * ranks_on_node <= available) return;
  throw ConfigError("key 'grid.cells': " + std::to_string(c.nx) + " x " + std::to_string(c.ny) + " x " +
                    std::to_string(c.nz) + " cells need about " + format_bytes(per_rank) + " per rank on " +
                    std::to_string(ranks) + " rank(s) (" + format_bytes(per_rank * ranks_on_node) + " for the " +
                    std::to_string(ranks_on_node) + " on this node), and the node has " + format_bytes(available) +
                    " available (MemAvailable, /proc/meminfo): run on more nodes, or a coarser grid, or set "
                    "grid.check_memory = false to run anyway");
}

void check_memory(const Config& c, const FlowParticles* particles, MPI_Comm comm) {
  int ranks = 1, on_node = 1;
  MPI_Comm_size(comm, &ranks);
  MPI_Comm node;
  MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &on_node);
  MPI_Comm_free(&node);
  on_every_rank(comm, [&] { check_memory(c, particles, ranks, on_node); });
}

}  // namespace turbid
