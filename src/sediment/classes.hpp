// The Eulerian sediment classes of a run and the work arrays of their bed exchange.
//
// Every [[scalars]] entry is transported the same way (flow/scalar_transport); the sediment
// classes among them (diameter > 0 or a settling speed) also count towards the total solids
// volume fraction (Richardson-Zaki hindering) and keep a deposit map (FlowState::deposit).
// Classes with erosion = true are entrained from their deposit by the Garcia-Parker law.
#pragma once

#include <vector>

#include "core/config.hpp"
#include "core/field.hpp"
#include "flow/scalar_transport.hpp"
#include "sediment/bed_exchange.hpp"

namespace turbid {

struct SedimentModel {
  std::vector<int> solid;        // scalars counted in the total solids fraction
  std::vector<int> settling;     // scalars with a settling velocity (they keep a deposit)
  std::vector<int> eroding;      // scalars with erosion
  std::vector<ErodingClass> erosion_params;  // per scalar (used for eroding ones)
  bool any_hindered = false;
  // Work arrays of the time step.
  Field alpha_sgs;               // nu_t / Sc_t, once per step, with the dynamic Sc_t only
  // Richardson-Zaki factors (1 - c_total)^n of the total solids fraction c_total, once per step
  // (from c^n, held over the RK stages), one field per distinct exponent n
  // (classes with equal n share one: all with Re_p <= 0.2 have n = 4.65, all with Re_p > 500
  // n = 2.39; in between n depends on Re_p), so a
  // hindered class costs no power function of its own. hindrance_of[s]: index, -1 if unhindered.
  std::vector<double> hindrance_exponent;
  std::vector<Field> hindrance;
  std::vector<int> hindrance_of;
  // With two or more scalars: one field of the mixture's excess density sum_k R_k c_k, per stage,
  // which the momentum equation reads as a single scalar with R = 1 (one load per cell instead
  // of one per class at each of the faces that average it).
  std::vector<Field> mixture;
  std::vector<std::vector<double>> deposit0;        // deposit at the start of the step
  std::vector<std::vector<double>> net_deposition;  // deposition - erosion of the current stage, per column
  std::vector<std::vector<double>> erosion;         // erosion flux of the current stage, per column
  std::vector<double> ustar, deposit_total;
  // A bed of two or more settling classes with erosion: their diameters, the deposit's size
  // distribution per column and each eroding class's factor lambda (d/d50)^0.2 of Z from it
  // (straining and hiding in the entrainment law), once per step.
  std::vector<double> settling_diameter;
  BedSizes bed_sizes;
  std::vector<std::vector<double>> bed_mixture_factor;  // per scalar (eroding ones), per column
  bool mixed_bed = false;
  bool all_diameters = false;  // every settling class has a diameter (a size distribution exists)
};

// Sets up the classes and the work arrays for a local block of nx x nz bed columns and fields
// shaped like `like`; deposit gets one (zero) map per settling scalar, empty for the others.
SedimentModel make_sediment_model(const Config& c, const Field& like, int nx, int nz,
                                  std::vector<std::vector<double>>& deposit);

// The bed-exchange arrays of scalar s for its transport sweep: hindrance factors, erosion and
// net-deposition maps where the class has them.
BedExchange bed_exchange(SedimentModel& sed, int s);

// The mixture excess density sum_k R_k c_k into sed.mixture[0] (two or more scalars), and with
// hindrance_too the Richardson-Zaki factors of the total solids fraction into sed.hindrance
// (when a class is hindered); ghosts included, classes summed in their order.
void update_stage_sums(SedimentModel& sed, const std::vector<double>& excess_density_ratio, const std::vector<Field>& c,
                       bool hindrance_too);

}  // namespace turbid
