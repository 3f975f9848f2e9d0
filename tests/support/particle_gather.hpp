#pragma once
// Every particle's position (or another vector) by id, gathered on every rank of the DEM's
// communicator (tests that compare a run on several ranks with one on a single rank). With `wrap`
// (gather_positions), positions are brought into the box along periodic axes (a particle past a
// periodic face is wrapped at the next build only, so two layouts may hold it on either side).
#include <mpi.h>

#include <cmath>
#include <map>
#include <vector>

#include "particles/dem_system.hpp"

namespace turbid::testing {

// A vector property of every particle by id (value(p, i) for local particle i), gathered on
// every rank of the DEM's communicator.
template <class Value>
std::map<int64_t, Vec3> gather_by_id(const DemSystem& dem, Value value) {
  const ParticleStore& p = dem.particles();
  const DemPartition& part = dem.partition();
  std::vector<double> mine;
  for (size_t i = 0; i < p.n_local; ++i) {
    const Vec3 x = value(p, i);
    mine.insert(mine.end(), {double(p.id[i]), x.x, x.y, x.z});
  }
  int n = static_cast<int>(mine.size()), size = 1;
  MPI_Comm_size(part.comm, &size);
  std::vector<int> counts(static_cast<size_t>(size)), displs(static_cast<size_t>(size));
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, part.comm);
  int total = 0;
  for (int r = 0; r < size; ++r) {
    displs[static_cast<size_t>(r)] = total;
    total += counts[static_cast<size_t>(r)];
  }
  std::vector<double> all(static_cast<size_t>(total));
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, part.comm);
  std::map<int64_t, Vec3> out;
  for (size_t k = 0; k < all.size(); k += 4) out[std::llround(all[k])] = {all[k + 1], all[k + 2], all[k + 3]};
  return out;
}

inline std::map<int64_t, Vec3> gather_positions(const DemSystem& dem, bool wrap = false) {
  const DemPartition& part = dem.partition();
  const Vec3 l = dem.settings().box_hi - dem.settings().box_lo, lo = dem.settings().box_lo;
  return gather_by_id(dem, [&](const ParticleStore& p, size_t i) {
    Vec3 x = p.pos[i];
    if (wrap && part.periodic_x) x.x -= l.x * std::floor((x.x - lo.x) / l.x);
    if (wrap && part.periodic_z) x.z -= l.z * std::floor((x.z - lo.z) / l.z);
    return x;
  });
}

}  // namespace turbid::testing
