#pragma once
// Field snapshots for ParaView: VTK XML rectilinear grids, one .vtr piece per rank, a .pvtr that
// assembles them, and fields.pvd, the time collection a user opens. Cell data: velocity
// (interpolated to cell centres), pressure, nu_t, every scalar. Float32, raw appended binary.
#include <string>
#include <vector>

#include "solver/simulation.hpp"

namespace turbid {

// One cell-data array of a VTK piece: `components` values per cell of the rank's block, i fastest.
struct VtkArray {
  std::string name;
  int components = 1;
  std::vector<float> data;
};

// Writes the rank's block as folder/STEM_rNNNN.vtr and, on rank 0, folder/STEM.pvtr that
// assembles the pieces (the folder must exist). Collective. Returns the .pvtr's file name.
std::string write_rectilinear(const Grid& g, const Decomp& d, const std::string& folder, const std::string& stem,
                              const std::vector<VtkArray>& arrays);

struct SnapshotIndex {
  std::vector<std::pair<double, std::string>> entries;  // (time, .pvtr file name)
};

// Writes snapshot number n at the current time into dir/fields/, and rewrites dir/fields.pvd
// (rank 0). Collective.
void write_snapshot(const Simulation& sim, const std::string& dir, int n, SnapshotIndex& index);

}  // namespace turbid
