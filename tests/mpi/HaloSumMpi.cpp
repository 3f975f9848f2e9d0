// reverse_halo_sum, the adjoint of the halo exchange that the particle-to-grid transfer uses:
// every rank writes a value into every cell of its block, ghosts included (as a particle near a
// face deposits into cells of the neighbour's block), and after the sum each interior cell must
// hold exactly the sum of all values written, by any rank, at the cells standing for it: its own
// cell, a neighbour's ghost over it, or across a periodic face an image of it. Values are small
// integers, so every sum is exact whatever its order. Ghosts on a physical face stay as written;
// a periodic domain conserves the total. On 2 ranks split along x and along z, with periodic and
// with wall faces, and on one rank (the periodic images of its own cells).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

#include "core/field.hpp"
#include "core/grid.hpp"
#include "parallel/decomp.hpp"

namespace turbid {
namespace {

constexpr int kNx = 12, kNy = 5, kNz = 6, kNg = 2;

double written(int rank, int ig, int j, int kg) {  // what rank writes at global position (ig, j, kg)
  return 1 + rank + 2 * (((ig + 7) * 7 + (j + 7) * 3 + (kg + 7) * 11) % 13);
}

int wrap(int i, int n, bool periodic) { return periodic ? ((i % n) + n) % n : i; }

void check(MPI_Comm comm, int px, int pz, bool periodic) {
  std::vector<double> y(kNy + 1);
  for (int j = 0; j <= kNy; ++j) y[j] = 0.1 * j;
  const Grid g = Grid::make(kNx, kNy, kNz, 1.2, 0.5, 0.6, y);
  Decomp d = make_decomp(comm, g, periodic, periodic, px, pz);
  ASSERT_EQ(d.px, px);
  ASSERT_EQ(d.pz, pz);
  Field f(d.nxl, kNy, d.nzl, kNg);
  double mine = 0;
  for (int k = -kNg; k < d.nzl + kNg; ++k)
    for (int j = -kNg; j < kNy + kNg; ++j)
      for (int i = -kNg; i < d.nxl + kNg; ++i) {
        f(i, j, k) = written(d.rank, d.i0 + i, j, d.k0 + k);
        mine += f(i, j, k);
      }
  reverse_halo_sum(d, f);
  // Along each axis a position of this block is its own (interior), beyond a wall of the domain
  // (a physical ghost: kept, for the caller), or a ghost of another block's cell, which is
  // emptied into that cell. A position that is this rank's along both axes must hold what every
  // rank wrote at the positions standing for it; every other position must be empty.
  auto mine_along = [&](int q, int q0, int nl, int n) { return (q >= q0 && q < q0 + nl) || (!periodic && (q < 0 || q >= n)); };
  long wrong = 0, ghosts_wrong = 0;
  double interior = 0;
  for (int k = -kNg; k < d.nzl + kNg; ++k)
    for (int j = 0; j < kNy; ++j)
      for (int i = -kNg; i < d.nxl + kNg; ++i) {
        const int ig = d.i0 + i, kg = d.k0 + k;
        const bool kept = mine_along(ig, d.i0, d.nxl, kNx) && mine_along(kg, d.k0, d.nzl, kNz);
        double want = 0;
        for (int cx = 0; kept && cx < d.px; ++cx)
          for (int cz = 0; cz < d.pz; ++cz) {
            const int r = cx * d.pz + cz, i0 = d.x_start[cx], k0 = d.z_start[cz];
            for (int kk = k0 - kNg; kk < k0 + d.z_count[cz] + kNg; ++kk)
              for (int ii = i0 - kNg; ii < i0 + d.x_count[cx] + kNg; ++ii)
                if (wrap(ii, kNx, periodic) == ig && wrap(kk, kNz, periodic) == kg) want += written(r, ii, j, kk);
          }
        const bool inside = i >= 0 && i < d.nxl && k >= 0 && k < d.nzl;
        (inside ? wrong : ghosts_wrong) += f(i, j, k) != want;
        if (inside) interior += f(i, j, k);
      }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(ghosts_wrong, 0);
  if (periodic) {  // nothing lost: y ghosts aside (they travel with their column, not into it)
    double y_ghosts = 0;
    for (int k = 0; k < d.nzl; ++k)
      for (int j : {-2, -1, kNy, kNy + 1})
        for (int i = 0; i < d.nxl; ++i) y_ghosts += f(i, j, k);
    EXPECT_EQ(global_sum(d, interior + y_ghosts), global_sum(d, mine));
  }
  free_decomp(d);
}

TEST(HaloSumMpi, XSplitPeriodic) { check(MPI_COMM_WORLD, 2, 1, true); }
TEST(HaloSumMpi, ZSplitPeriodic) { check(MPI_COMM_WORLD, 1, 2, true); }
TEST(HaloSumMpi, XSplitWalls) { check(MPI_COMM_WORLD, 2, 1, false); }
TEST(HaloSumMpi, ZSplitWalls) { check(MPI_COMM_WORLD, 1, 2, false); }
TEST(HaloSumMpi, OneRankPeriodic) { check(MPI_COMM_SELF, 1, 1, true); }

}  // namespace
}  // namespace turbid
