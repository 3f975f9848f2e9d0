#pragma once
// Diagnostics of the Lagrangian particles per size bin (diagnostics.particle_bins: edges of the
// real diameter; a parcel counts with the diameter of the real particles it stands for and
// their whole mass):
//   - the particle budget per bin [kg]: injected = suspended + bed + removed (out through open
//     faces), which holds to round-off since each side is summed from the same particle masses;
//   - on the bed: a particle slower than diagnostics.particle_bed_speed that touches a wall or
//     another particle (overlap at the last force evaluation); suspended: every other one;
//   - deposit maps: the mass per bed area [kg/m2] of the particles on the bed, per bin, on the
//     (x, z) cells of the fluid grid, as the Eulerian deposit maps (sediment_diagnostics.hpp);
//   - the particles' suspended load per unit width, Q_s,p(x) = sum over the suspended particles
//     in the x column of V_p u_p / (dx Lz) [m2/s] (V_p the solid volume), the Lagrangian
//     counterpart of the Eulerian Q_s (seed paper eq. 9).
// write_particle_sample writes RUN/samples/particle_{deposit,channel}_<tag>.csv (rank 0).
#include <string>
#include <vector>

#include "particles/dem_system.hpp"
#include "solver/simulation.hpp"

namespace turbid {

// A name for bin b of the edges, e.g. "12-25um".
std::string particle_bin_name(const std::vector<double>& edges, size_t b);

// Which local particles are on the bed.
std::vector<uint8_t> particles_on_bed(const DemSystem& dem, double bed_speed);

struct ParticleBinBudget {  // global, kg per bin
  std::vector<double> injected, suspended, bed, removed;
  // |injected - suspended - bed - removed| over the injected mass, the worst bin.
  double relative_error() const;
};
ParticleBinBudget particle_bin_budget(const DemSystem& dem, double bed_speed);  // collective

// Deposit per bin as mass per bed area [kg/m2] on the global (x, z) bed cells, index
// b * nx * nz + i + nx k, of the local particles flagged in `bed` (particles_on_bed; collective,
// every rank gets it).
std::vector<double> particle_deposit_maps(const Simulation& sim, const std::vector<uint8_t>& bed);

// The writers below take the local particles' bed flags (particles_on_bed), formed once per sample.
// Writes RUN/samples/particle_deposit_<tag>.csv and particle_channel_<tag>.csv. Collective.
void write_particle_sample(const Simulation& sim, const std::string& run_dir, const std::string& tag,
                           const std::vector<uint8_t>& bed);

// Writes RUN/samples/particles_<tag>.csv: every particle's position, real diameter, age (time
// since injection) and whether it is on the bed (rank 0 writes what it gathers). Collective.
void write_particle_positions(const Simulation& sim, const std::string& run_dir, const std::string& tag,
                              const std::vector<uint8_t>& bed);

// Writes RUN/samples/bed_<tag>.csv: per (x, z) bed cell the deposited mass per area of the
// Eulerian classes (all settling classes) and of the particles on the bed (all sizes), and the
// thickness of each, mass / (rho_s (1 - porosity)), and their sum (bed: empty without particles).
// Collective.
void write_bed_sample(const Simulation& sim, const std::string& run_dir, const std::string& tag,
                      const std::vector<uint8_t>& bed, double porosity);

}  // namespace turbid
