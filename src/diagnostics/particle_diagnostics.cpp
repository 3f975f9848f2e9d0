#include "diagnostics/particle_diagnostics.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "diagnostics/sediment_diagnostics.hpp"
#include "io/run_dir.hpp"

namespace turbid {

std::string particle_bin_name(const std::vector<double>& edges, size_t b) {
  char s[64];
  std::snprintf(s, sizeof s, "%.4g-%.4gum", 1e6 * edges[b], 1e6 * edges[b + 1]);
  return s;
}

std::vector<uint8_t> particles_on_bed(const DemSystem& dem, double bed_speed) {
  std::vector<uint8_t> bed = dem.in_contact();
  const ParticleStore& p = dem.particles();
  for (size_t i = 0; i < p.n_local; ++i) bed[i] = bed[i] && norm2(p.vel[i]) < bed_speed * bed_speed;
  return bed;
}

double ParticleBinBudget::relative_error() const {
  double worst = 0.0;
  for (size_t b = 0; b < injected.size(); ++b)
    if (injected[b] > 0)
      worst = std::max(worst, std::abs(injected[b] - suspended[b] - bed[b] - removed[b]) / injected[b]);
  return worst;
}

ParticleBinBudget particle_bin_budget(const DemSystem& dem, double bed_speed) {
  const size_t nb = dem.injected_mass_by_bin().size();
  std::vector<double> v(4 * nb, 0.0);
  const ParticleStore& p = dem.particles();
  const std::vector<uint8_t> bed = particles_on_bed(dem, bed_speed);
  for (size_t i = 0; i < p.n_local; ++i)
    if (const int b = dem.size_bin(i); b >= 0) v[(bed[i] ? 2 : 1) * nb + size_t(b)] += p.mass(i);
  for (size_t b = 0; b < nb; ++b) {
    v[b] = dem.injected_mass_by_bin()[b];
    v[3 * nb + b] = dem.removed_mass_by_bin()[b];
  }
  MPI_Allreduce(MPI_IN_PLACE, v.data(), int(v.size()), MPI_DOUBLE, MPI_SUM, dem.partition().comm);
  auto part = [&](size_t q) { return std::vector<double>(v.begin() + long(q * nb), v.begin() + long((q + 1) * nb)); };
  return {part(0), part(1), part(2), part(3)};
}

namespace {

// The (x, z) bed cell of a position (global index i + nx k).
size_t bed_cell(const Grid& g, const Vec3& x) {
  const int i = std::clamp(int(x.x / g.dx), 0, g.nx - 1), k = std::clamp(int(x.z / g.dz), 0, g.nz - 1);
  return size_t(i) + size_t(g.nx) * size_t(k);
}

}  // namespace

std::vector<double> particle_deposit_maps(const Simulation& sim, const std::vector<uint8_t>& bed) {
  const Grid& g = sim.grid;
  const DemSystem& dem = *sim.particles->dem;
  const size_t nb = dem.injected_mass_by_bin().size(), cells = size_t(g.nx) * size_t(g.nz);
  std::vector<double> map(nb * cells, 0.0);
  const ParticleStore& p = dem.particles();
  const double area = g.dx * g.dz;
  for (size_t i = 0; i < p.n_local; ++i)
    if (const int b = dem.size_bin(i); b >= 0 && bed[i]) map[size_t(b) * cells + bed_cell(g, p.pos[i])] += p.mass(i) / area;
  MPI_Allreduce(MPI_IN_PLACE, map.data(), int(map.size()), MPI_DOUBLE, MPI_SUM, sim.decomp.comm);
  return map;
}

void write_particle_sample(const Simulation& sim, const std::string& run_dir, const std::string& tag, double bed_speed) {
  const Grid& g = sim.grid;
  const DemSystem& dem = *sim.particles->dem;
  const std::vector<double>& edges = dem.size_bin_edges();
  const size_t nb = dem.injected_mass_by_bin().size(), nx = size_t(g.nx), cells = nx * size_t(g.nz);
  const std::vector<uint8_t> bed = particles_on_bed(dem, bed_speed);
  const std::vector<double> maps = particle_deposit_maps(sim, bed);
  // Suspended load per unit width per bin and x column.
  std::vector<double> qs(nb * nx, 0.0);
  const ParticleStore& p = dem.particles();
  const double per_width = 1.0 / (g.dx * g.lz);
  const auto& materials = dem.settings().materials;
  for (size_t i = 0; i < p.n_local; ++i) {
    const int b = dem.size_bin(i);
    if (b < 0 || bed[i]) continue;
    const double volume = p.mass(i) / materials[size_t(p.material[i])].density;
    qs[size_t(b) * nx + bed_cell(g, p.pos[i]) % nx] += volume * p.vel[i].x * per_width;
  }
  MPI_Allreduce(MPI_IN_PLACE, qs.data(), int(qs.size()), MPI_DOUBLE, MPI_SUM, sim.decomp.comm);
  if (sim.decomp.rank != 0) return;
  const std::string dir = run_dir + "/samples";
  std::filesystem::create_directories(dir);
  char head[160];
  std::snprintf(head, sizeof head, "# t = %.6g s, tag %s\n", sim.st.time, tag.c_str());
  {
    std::vector<std::string> names;
    std::vector<std::vector<double>> per_bin;
    for (size_t b = 0; b < nb; ++b) {
      names.push_back("deposit_" + particle_bin_name(edges, b));
      per_bin.emplace_back(maps.begin() + long(b * cells), maps.begin() + long((b + 1) * cells));
    }
    write_file_atomic(dir + "/particle_deposit_" + tag + ".csv", bed_map_csv(g, head, names, per_bin, "deposit_particles"));
  }
  {
    std::ostringstream o;
    o.precision(9);
    o << head << "x";
    for (size_t b = 0; b < nb; ++b) o << ",qs_" << particle_bin_name(edges, b);
    o << ",qs_particles\n";
    for (size_t i = 0; i < nx; ++i) {
      o << g.x_centre(int(i));
      double tot = 0.0;
      for (size_t b = 0; b < nb; ++b) {
        o << "," << qs[b * nx + i];
        tot += qs[b * nx + i];
      }
      o << "," << tot << "\n";
    }
    write_file_atomic(dir + "/particle_channel_" + tag + ".csv", o.str());
  }
}

}  // namespace turbid
