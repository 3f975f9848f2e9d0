#pragma once
// MPI domain decomposition into y-pencils: the ranks form a px x pz Cartesian grid over (x, z);
// each owns a block of columns and the full height. Vertical work is rank-local.
#include <mpi.h>

#include <string>
#include <vector>

#include "core/field.hpp"
#include "core/grid.hpp"

namespace turbid {

struct Decomp {
  MPI_Comm comm = MPI_COMM_NULL;    // Cartesian communicator (px x pz)
  MPI_Comm comm_x = MPI_COMM_NULL;  // ranks with the same z block (varying x coordinate)
  MPI_Comm comm_z = MPI_COMM_NULL;  // ranks with the same x block (varying z coordinate)
  int rank = 0, size = 1;
  int px = 1, pz = 1;               // process grid
  int cx = 0, cz = 0;               // this rank's coordinates
  bool periodic_x = false, periodic_z = false;
  int west = MPI_PROC_NULL, east = MPI_PROC_NULL;    // x neighbours
  int south = MPI_PROC_NULL, north = MPI_PROC_NULL;  // z neighbours (z-, z+)
  int i0 = 0, nxl = 0;  // first global x cell, local count
  int k0 = 0, nzl = 0;  // first global z cell, local count
  std::vector<int> x_start, x_count;  // per x coordinate
  std::vector<int> z_start, z_count;  // per z coordinate
  mutable std::vector<double> halo_buffer;  // packing space of the x halo exchange (reused)

  bool owns_west_boundary() const { return cx == 0; }
  bool owns_east_boundary() const { return cx == px - 1; }
  bool owns_south_boundary() const { return cz == 0; }
  bool owns_north_boundary() const { return cz == pz - 1; }
};

// Splits n items into p contiguous parts; the first n % p parts get one extra (the rule of every
// distribution in the code: home blocks and pencils).
void split_evenly(int n, int p, std::vector<int>& start, std::vector<int>& count);

// Splits the grid over the ranks of `world`. px = pz = 0: the automatic process grid
// (auto_process_grid); one of them 0: the other divides the ranks.
Decomp make_decomp(MPI_Comm world, const Grid& g, bool periodic_x, bool periodic_z, int px = 0, int pz = 0);
// The process grid make_decomp builds for size ranks from the requested px, pz (0: choose; see
// make_decomp), into px and pz; returns why it cannot work (a grid.cells or rank-count problem,
// in words a user can act on), or "" when it can.
std::string resolve_process_grid(const Grid& g, int size, int& px, int& pz);
// The automatic process grid px x pz = size for grid g: the cheapest halo exchange per rank (see
// decomp.cpp), with at least 2 ng (else ng) cells per rank along each split axis where possible.
void auto_process_grid(const Grid& g, int size, int& px, int& pz);
// The automatic process grid before 2026-12-15 (and the last fallback of auto_process_grid):
// split x, moving factors to z while x has fewer than 2 ng cells per rank.
void x_first_process_grid(const Grid& g, int size, int& px, int& pz);
void free_decomp(Decomp& d);

// Fills the ghost layers of f from the neighbouring ranks (and periodic images). Ghosts on a
// physical (non-periodic) boundary are left to the boundary conditions.
void exchange_halo(const Decomp& d, Field& f);
// The two halves of exchange_halo, for boundary fills that must interleave with them: x slabs
// span interior k only; z slabs span all i and j, ghosts included.
void exchange_halo_x(const Decomp& d, Field& f);
void exchange_halo_z(const Decomp& d, Field& f);

// The adjoint of exchange_halo: what lies in the ghost layers of f (a particle's contribution
// deposited near a rank face or a periodic face) is added onto the interior cells those ghosts
// stand for, on the neighbouring rank or, along a periodic axis one rank spans, on this one; the
// ghosts so emptied are zeroed. z first (whole planes, x ghosts included, so corner deposits
// travel on), then x (all planes, so that what lies beyond a z wall reaches the rank owning its
// x column). Ghosts beyond a physical boundary stay on the rank owning the cells they extend, for
// the caller to fold or drop. y ghosts travel with their column and are not folded.
void reverse_halo_sum(const Decomp& d, Field& f);

// Global reductions.
double global_sum(const Decomp& d, double v);
double global_max(const Decomp& d, double v);
double global_min(const Decomp& d, double v);

}  // namespace turbid
