#pragma once
// One bed for the Eulerian classes and the Lagrangian particles (particles.join_bed, with an
// eroding class): the particles at rest on the floor (slower than diagnostics.particle_bed_speed
// and touching a wall or another particle, as the particle budget counts them) are part of the
// bed that the eroding classes are entrained from (sediment/bed_exchange.hpp):
//   - the class fraction F_k = D_k / (sum_m D_m + P) of a bed column counts the particles' solid
//     volume per bed area P as bed too, so a fine class under a particle bed is a smaller part of
//     the bed surface and erodes less;
//   - the straining and hiding of the mixture (sigma_phi, d50 of the bed surface) take the
//     particles' real diameters, in quarter-phi bins over the injectors' size range (each bin at
//     the geometric mean of its edges): fines among coarse grains are hidden, (d / d50)^0.2 < 1.
// The particles feel the water as they do elsewhere (drag, contacts): re-suspension by drag is
// the DEM's. What is not modelled: fines filling the pores of the particle bed, the particle bed
// as a raised floor for the concentration fields (the fines deposit on and erode from y = 0 of
// their grid), the fines' deposit shielding particles.
#include <vector>

#include "core/grid.hpp"
#include "parallel/decomp.hpp"
#include "particles/dem_system.hpp"

namespace turbid {

struct SharedBed {
  std::vector<double> edges;     // real diameter bin edges [m], quarter phi
  std::vector<double> diameter;  // a bin's diameter: the geometric mean of its edges
  std::vector<std::vector<double>> volume;  // per bin, per local bed column (i + nxl k): m3/m2
  std::vector<double> total;                // per local bed column: the sum over the bins
};

// Quarter-phi bins covering [d_lo, d_hi] (real diameters, m), aligned to phi = k / 4.
SharedBed make_shared_bed(double d_lo, double d_hi);

// The solid volume per bed area of the particles on the bed, per bin and local bed column (a
// particle counts in the column of its centre, whichever rank holds it). Collective.
void gather_particle_bed(const DemSystem& dem, const Grid& g, const Decomp& d, double bed_speed, SharedBed& bed);

}  // namespace turbid
