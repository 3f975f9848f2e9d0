#pragma once
// Particles across ranks. The DEM box is split over (x, z) like the fluid's y-pencils (px x pz
// ranks, each owning full-height columns; parallel/decomp.hpp), so particles resting on the
// bed stay rank-local. After a neighbour-list build criterion fires:
//   1. migrate: particles whose centre left the rank's block move to the owner, with their
//      contact records (history.hpp);
//   2. exchange_ghosts: copies of particles within `width` of a block face go to the neighbour,
//      x faces first, then z faces including the x-ghosts, so corner neighbours are covered;
//   3. between builds, update_ghosts refreshes the ghosts' position, velocity and spin over the
//      same send lists every step.
// Periodic axes (x and z, where the flow is periodic): a particle that crossed a periodic face is
// wrapped at the next build (DemSystem), and ghosts sent across the face carry the shifted
// position of their image (GhostPlan::shift), also to the rank itself when one rank spans the axis.
#include <mpi.h>

#include <array>
#include <vector>

#include "particles/history.hpp"
#include "particles/particle_store.hpp"

namespace turbid {

struct DemPartition {
  MPI_Comm comm = MPI_COMM_SELF;
  int rank = 0, size = 1, px = 1, pz = 1, cx = 0, cz = 0;
  Vec3 box_lo, box_hi;
  double x_lo = 0, x_hi = 0, z_lo = 0, z_hi = 0;  // owned block (x_hi, z_hi exclusive)
  // Block edges along x (px + 1) and z (pz + 1) when the blocks are not of equal length (a flow
  // case: the fluid's column blocks); empty: equal blocks.
  std::vector<double> x_edges, z_edges;
  bool periodic_x = false, periodic_z = false;
  int west = MPI_PROC_NULL, east = MPI_PROC_NULL, south = MPI_PROC_NULL, north = MPI_PROC_NULL;
  int owner_of(const Vec3& x) const;
  bool owns(const Vec3& x) const { return owner_of(x) == rank; }
  // Whether ghosts are exchanged at all: several ranks, or periodic images of one's own.
  bool exchanges() const { return size > 1 || periodic_x || periodic_z; }
};
// Splits the box over the ranks of comm (px, pz <= 0: chosen by MPI_Dims_create, x first) in
// equal blocks, with walls or open faces all round.
DemPartition make_partition(MPI_Comm comm, const Vec3& lo, const Vec3& hi, int px = 0, int pz = 0);
// The partition of given blocks: x_edges (px + 1 increasing values from lo.x to hi.x) and z_edges
// (pz + 1) over a px x pz process grid whose rank (cx, cz) is cx * pz + cz in comm, the layout of
// the fluid's Decomp; periodic axes link the first and last blocks.
DemPartition make_partition(MPI_Comm comm, const Vec3& lo, const Vec3& hi, std::vector<double> x_edges,
                            std::vector<double> z_edges, bool periodic_x, bool periodic_z);

struct GhostPlan {
  std::array<std::vector<uint32_t>, 4> send;  // to west, east, south, north
  std::array<Vec3, 4> shift{};                // added to a ghost's position (periodic images)
  std::array<size_t, 4> recv_start{}, recv_count{};  // ghosts received from east, west, north, south
};

// Moves particles that left this rank's block; returns how many left.
size_t migrate(ParticleStore& p, ContactRecords& rec, const DemPartition& part);
void exchange_ghosts(ParticleStore& p, const DemPartition& part, double width, GhostPlan& plan);
void update_ghosts(ParticleStore& p, const DemPartition& part, const GhostPlan& plan);

}  // namespace turbid
