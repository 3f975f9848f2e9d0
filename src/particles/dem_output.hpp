#pragma once
// ParaView output of the particles: every rank writes its particles as VTK XML PolyData
// (particles/snap_NNNNN_rR.vtp, binary appended data), rank 0 writes the parallel index
// snap_NNNNN.pvtp and particles.pvd, the collection of all snapshots with their times (open it
// in ParaView and apply "Point Gaussian" or Glyph -> Sphere scaled by diameter).
// Fields: velocity, omega, diameter, age (time since injection), id, material, weight.
#include <mpi.h>

#include <string>
#include <vector>

#include "particles/dem_system.hpp"
#include "particles/particle_store.hpp"

namespace turbid {

class ParticleWriter {
 public:
  ParticleWriter(std::string run_dir, MPI_Comm comm);
  // Writes the next snapshot (collective). With the fluid's action on the particles (coupling;
  // arrays aligned with the store) it adds fluid_velocity, slip_velocity (fluid - particle),
  // drag_force [N] and reynolds (|slip| d / nu, d the real diameter) to the fields.
  void write(const ParticleStore& p, double time, const FluidRelaxation* fluid = nullptr, double nu = 0);
  // Continues the numbering and index of an earlier part of the run (a restart): count
  // snapshots written, index the (time, file) list of rank 0 (empty on the others).
  void resume(int count, std::vector<std::pair<double, std::string>> index) {
    count_ = count;
    entries_ = std::move(index);
  }
  const std::vector<std::pair<double, std::string>>& index() const { return entries_; }

 private:
  std::string dir_;
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1, count_ = 0;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace turbid
