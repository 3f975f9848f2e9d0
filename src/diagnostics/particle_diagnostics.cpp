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

void write_particle_sample(const Simulation& sim, const std::string& run_dir, const std::string& tag,
                           const std::vector<uint8_t>& bed) {
  const Grid& g = sim.grid;
  const DemSystem& dem = *sim.particles->dem;
  const std::vector<double>& edges = dem.size_bin_edges();
  const size_t nb = dem.injected_mass_by_bin().size(), nx = size_t(g.nx), cells = nx * size_t(g.nz);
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

namespace {

// Every particle's x, y, z, real diameter, age and bed flag, gathered on rank 0 (empty elsewhere).
std::vector<double> gather_particles(const Simulation& sim, const std::vector<uint8_t>& bed) {
  const ParticleStore& p = sim.particles->dem->particles();
  constexpr int kCols = 6;
  std::vector<double> mine;
  mine.reserve(kCols * p.n_local);
  for (size_t i = 0; i < p.n_local; ++i)
    mine.insert(mine.end(), {p.pos[i].x, p.pos[i].y, p.pos[i].z, p.real_diameter(i), sim.st.time - p.t_inject[i],
                             bed[i] ? 1.0 : 0.0});
  const MPI_Comm comm = sim.decomp.comm;
  int ranks = 1, n = int(mine.size());
  MPI_Comm_size(comm, &ranks);
  std::vector<int> counts(static_cast<size_t>(ranks)), offsets(static_cast<size_t>(ranks), 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  for (size_t r = 1; r < counts.size(); ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> all(sim.decomp.rank == 0 ? size_t(offsets.back() + counts.back()) : 0);
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0, comm);
  return all;
}

}  // namespace

void write_particle_positions(const Simulation& sim, const std::string& run_dir, const std::string& tag,
                              const std::vector<uint8_t>& bed) {
  const std::vector<double> all = gather_particles(sim, bed);
  if (sim.decomp.rank != 0) return;
  std::ostringstream o;
  o.precision(7);
  o << "# t = " << sim.st.time << " s, tag " << tag << "; age: time since injection [s]; bed: 1 on the bed\n";
  o << "x,y,z,diameter,age,bed\n";
  for (size_t q = 0; q + 5 < all.size(); q += 6)
    o << all[q] << "," << all[q + 1] << "," << all[q + 2] << "," << all[q + 3] << "," << all[q + 4] << ","
      << int(all[q + 5]) << "\n";
  const std::string dir = run_dir + "/samples";
  std::filesystem::create_directories(dir);
  write_file_atomic(dir + "/particles_" + tag + ".csv", o.str());
}

void write_bed_sample(const Simulation& sim, const std::string& run_dir, const std::string& tag,
                      const std::vector<uint8_t>& bed, double porosity) {
  const Grid& g = sim.grid;
  const size_t cells = size_t(g.nx) * size_t(g.nz);
  // mass per area of the classes, of the particles; solid volume per area of each
  std::vector<double> mass_c(cells, 0.0), vol_c(cells, 0.0), part(2 * cells, 0.0);
  for (size_t s = 0; s < sim.cfg.scalars.size(); ++s) {
    if (sim.st.deposit[s].empty()) continue;
    const std::vector<double> m = deposit_map(sim, int(s));
    for (size_t q = 0; q < cells; ++q) {
      mass_c[q] += m[q];
      vol_c[q] += m[q] / sim.cfg.scalars[s].grain_density;
    }
  }
  if (sim.particles) {
    const DemSystem& dem = *sim.particles->dem;
    const ParticleStore& p = dem.particles();
    const auto& materials = dem.settings().materials;
    const double area = g.dx * g.dz;
    for (size_t i = 0; i < p.n_local; ++i) {
      if (!bed[i]) continue;
      const size_t q = bed_cell(g, p.pos[i]);
      part[q] += p.mass(i) / area;
      part[cells + q] += p.mass(i) / materials[size_t(p.material[i])].density / area;
    }
    MPI_Allreduce(MPI_IN_PLACE, part.data(), int(part.size()), MPI_DOUBLE, MPI_SUM, sim.decomp.comm);
  }
  if (sim.decomp.rank != 0) return;
  std::ostringstream o;
  o.precision(9);
  o << "# t = " << sim.st.time << " s, tag " << tag << "; mass per bed area [kg/m2], thickness [m] at porosity "
    << porosity << "\nx,z,mass_classes,mass_particles,thickness_classes,thickness_particles,thickness\n";
  const double solid = 1.0 - porosity;
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < g.nx; ++i) {
      const size_t q = size_t(i) + size_t(g.nx) * size_t(k);
      const double tc = vol_c[q] / solid, tp = part[cells + q] / solid;
      o << g.x_centre(i) << "," << g.z_centre(k) << "," << mass_c[q] << "," << part[q] << "," << tc << "," << tp << ","
        << tc + tp << "\n";
    }
  const std::string dir = run_dir + "/samples";
  std::filesystem::create_directories(dir);
  write_file_atomic(dir + "/bed_" + tag + ".csv", o.str());
}

}  // namespace turbid
