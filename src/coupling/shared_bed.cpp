#include "coupling/shared_bed.hpp"

#include <algorithm>
#include <cmath>

#include <mpi.h>

#include "diagnostics/particle_diagnostics.hpp"

namespace turbid {

SharedBed make_shared_bed(double d_lo, double d_hi) {
  SharedBed b;
  // phi = -log2(d / 1 mm): quarter-phi edges from above d_hi's phi down to below d_lo's
  const double phi_lo = std::floor(4 * -std::log2(d_hi / 1e-3)) / 4, phi_hi = std::ceil(4 * -std::log2(d_lo / 1e-3)) / 4;
  const int n = std::max(1, int(std::lround(4 * (phi_hi - phi_lo))));
  for (int k = n; k >= 0; --k) b.edges.push_back(1e-3 * std::exp2(-(phi_lo + 0.25 * k)));
  for (size_t k = 0; k + 1 < b.edges.size(); ++k) b.diameter.push_back(std::sqrt(b.edges[k] * b.edges[k + 1]));
  b.volume.assign(b.diameter.size(), {});
  return b;
}

void gather_particle_bed(const DemSystem& dem, const Grid& g, const Decomp& d, double bed_speed, SharedBed& bed) {
  // On the global columns, summed over the ranks: a particle counts in the column of its centre
  // whichever rank holds it (between migrations one may sit beyond its rank's block).
  const size_t nb = bed.diameter.size(), cells = size_t(g.nx) * size_t(g.nz);
  std::vector<double> map(nb * cells, 0.0);
  const std::vector<uint8_t> on_bed = particles_on_bed(dem, bed_speed);
  const ParticleStore& p = dem.particles();
  const auto& materials = dem.settings().materials;
  const double area = g.dx * g.dz;
  for (size_t i = 0; i < p.n_local; ++i) {
    if (!on_bed[i]) continue;
    const auto it = std::upper_bound(bed.edges.begin(), bed.edges.end(), p.real_diameter(i));
    const size_t b = size_t(std::clamp(int(it - bed.edges.begin()) - 1, 0, int(nb) - 1));
    const size_t ci = size_t(std::clamp(int(p.pos[i].x / g.dx), 0, g.nx - 1));
    const size_t ck = size_t(std::clamp(int(p.pos[i].z / g.dz), 0, g.nz - 1));
    map[b * cells + ci + size_t(g.nx) * ck] += p.mass(i) / materials[size_t(p.material[i])].density / area;
  }
  MPI_Allreduce(MPI_IN_PLACE, map.data(), int(map.size()), MPI_DOUBLE, MPI_SUM, d.comm);
  const size_t ncol = size_t(d.nxl) * size_t(d.nzl);
  bed.total.assign(ncol, 0.0);
  for (size_t b = 0; b < nb; ++b) {
    bed.volume[b].assign(ncol, 0.0);
    for (int k = 0; k < d.nzl; ++k)
      for (int i = 0; i < d.nxl; ++i) {
        const size_t q = size_t(i) + size_t(d.nxl) * size_t(k);
        const double v = map[b * cells + size_t(d.i0 + i) + size_t(g.nx) * size_t(d.k0 + k)];
        bed.volume[b][q] = v;
        bed.total[q] += v;
      }
  }
}

}  // namespace turbid
