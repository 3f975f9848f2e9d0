#pragma once
// A flow run: configuration, grid, decomposition, boundary conditions, models, state and the work
// arrays of the time step. Built once by make_simulation; advanced by advance() in step.cpp.
#include <memory>
#include <vector>

#include "core/config.hpp"
#include "coupling/particles_setup.hpp"
#include "core/grid.hpp"
#include "core/log.hpp"
#include "core/phase_times.hpp"
#include "flow/boundary.hpp"
#include "flow/les/sgs.hpp"
#include "flow/momentum.hpp"
#include "flow/operators.hpp"
#include "flow/poisson_fft.hpp"
#include "flow/scalar_transport.hpp"
#include "flow/state.hpp"
#include "parallel/decomp.hpp"
#include "sediment/classes.hpp"

namespace turbid {

struct FlowStatistics;  // diagnostics/statistics.hpp

struct Simulation {
  Config cfg;
  Grid grid;
  Decomp decomp;
  Extents ext;
  Boundaries bnd;
  SgsModel sgs;
  MomentumParams momentum;
  EdgeViscosity edge_viscosity;  // nu + nu_t on cell edges, refreshed with nu_t once per step
  std::vector<ScalarParams> scalars;
  std::unique_ptr<PoissonSolver> poisson;
  FlowState st;
  Log log;
  // Work arrays of the SSP-RK3 step: stage start values and tendencies.
  Field u0, v0, w0, fu, fv, fw, phi;
  // SGS Schmidt number of the scalars: the paper's dynamic one (eq. 6-7, per cell, formed with
  // the SGS diffusivity) or the constant schmidt_sgs.
  bool dynamic_schmidt = false;
  double schmidt_sgs = 1.0;
  std::vector<Field> c0;  // scalars at the start of the step (the first stage's output, swapped in)
  SedimentModel sediment;  // sediment classes, bed exchange and their work arrays
  double max_initial_scalar_divergence = 0.0;
  double max_acceleration = 0.0;  // bound on buoyancy + body force [m/s2], limits dt from rest
  double min_cell_size = 0.0;
  PhaseTimes phase_times;  // wall time per phase of advance() and stable_dt(), summed
  // Lagrangian particles of a [particles] section (null without one), on the fluid's partition.
  std::unique_ptr<ParticleSystem> particles;
  // Time statistics of a [statistics] section (null without one), checkpointed with the state.
  std::unique_ptr<FlowStatistics> statistics;

  Simulation() = default;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;
  ~Simulation();
};

Grid make_grid(const Config& c);
// Builds everything and sets the initial condition (projected to a divergence-free field). The
// start-up divergence check (as CaNS does) is stored in max_initial_scalar_divergence.
std::unique_ptr<Simulation> make_simulation(const Config& c, MPI_Comm comm, Log log);

// The reference value of each scalar: max of its initial and inflow values (the upper bound
// that transport must respect).
std::vector<double> scalar_reference(const Config& c);

// Advances the state by one time step dt (SSP-RK3, one projection per stage). Implemented in
// step.cpp.
void advance(Simulation& sim, double dt);
// The SGS diffusivity of the scalars with the paper's dynamic Schmidt number (eq. 5-7),
// alpha = nu_t / Sc_sgs, Sc_sgs from the local SGS Froude number and the buoyancy frequency of
// the mixture, N^2 = -g_y-component * d(sum_s R_s c_s)/dy (y bed-normal), from the stage's
// mixture field (or the single scalar); one pass over the cells, Sc_sgs is not stored. The
// ghosts take the ghost fill of nu_t (the Neumann copy, or the neighbour's values across a
// periodic or rank face), so each ghost holds nu_t / Sc_sgs of the cell nu_t's ghost came from.
// A row whose cells all have Sc_sgs = 1 exactly (sgs_schmidt_is_one: clear water, mixed or
// weakly stratified fluid) takes alpha = nu_t without the exponential.
// advance() forms the same rows inside the pass that forms nu_t's edge values (step.cpp), at
// the first stage; this stand-alone pass is declared here for the tests.
void dynamic_sgs_diffusivity(Simulation& sim, const Buoyancy& rho);
// The scalars' SGS diffusivity as the transport sweeps read it: scale times *field
// (ScalarSweepItem::alpha_scale). With the dynamic Sc_sgs (and an SGS model) the field
// sediment.alpha_sgs that advance() forms once a step; otherwise nu_t itself, times 1 / Sc_sgs
// for a constant Sc_sgs (a pass and a field fewer than alpha = nu_t / Sc_sgs stored: 0.7-0.9 ms a
// step on 480 000 cells, bench/RESULTS.md), and without an SGS model nu_t is 0.
struct SgsDiffusivity {
  const Field* field;
  double scale;
};
SgsDiffusivity scalar_sgs_diffusivity(const Simulation& sim);
// The largest stable/positivity-preserving time step for the current state.
double stable_dt(Simulation& sim);
// Max |div u| * (cell size / velocity scale) over the domain (global): a dimensionless check.
double max_divergence(Simulation& sim);

}  // namespace turbid
