#pragma once
// Lagrangian particles inside a flow case: the [particles] section of a case file, read against
// the flow's domain, boundaries and process grid, and the DEM built on the fluid's partition.
//
// One vocabulary with the flow: the particles' box is the flow domain [0, L] in x, y, z; what a
// particle meets at a face is the face's boundary type (boundary.*): a wall or free-slip face is
// a wall, a periodic axis is periodic for the particles too, an inflow or outflow face is open
// (a particle that crosses it leaves the domain and is counted, by number and mass, per face).
// Patches painted on a face are the fluid's; a particle meets the face's base type. Gravity is
// the flow's (domain.gravity tilted by domain.slope). The particle partition is the fluid's
// Decomp: the rank that owns a column of fluid cells owns the particles in it.
//
// coupling = "none": particles feel gravity, contacts and walls, not the fluid; "one_way": also
// the fluid's drag and buoyancy (coupling/fluid_forces.hpp); "two_way": and the water feels the
// drag's reaction, as a momentum source spread onto the velocity nodes around each particle;
// "four_way": and the particles collide (contacts between particles; in one- and two-way
// coupling they meet walls only).
#include <mpi.h>

#include <memory>
#include <string>

#include <toml++/toml.h>

#include "core/config.hpp"
#include "core/grid.hpp"
#include "coupling/plug_model.hpp"
#include "coupling/shared_bed.hpp"
#include "coupling/fluid_forces.hpp"
#include "flow/projection.hpp"
#include "flow/state.hpp"
#include "parallel/decomp.hpp"
#include "particles/dem_config.hpp"
#include "particles/dem_system.hpp"

namespace turbid {

// The floor of the fluid fraction in the water's volume-filtered equations (and the dense drag
// laws): a loose random packing has ~0.4; below 0.3 the fraction reflects the transfer kernel
// more than the packing.
inline constexpr double kFluidFractionFloor = 0.3;

// fluid_force_update = "auto": a particle keeps the water's forces of the fluid step's first
// evaluation over its DEM sub-steps while its drag relaxes less than this fraction of its slip
// over the fluid step (rate x dt_fluid below it); others are evaluated at every sub-step.
inline constexpr double kFluidForceHoldBelow = 1e-3;

struct FlowParticles {
  DemCase dem;                    // settings (box, faces, gravity from the flow), injectors, dt limits
  std::string coupling = "none";  // "none", "one_way", "two_way", "four_way"
  std::string drag = "schiller_naumann";  // drag law of the coupling (coupling/fluid_forces.hpp)
  double added_mass = 0.5;                // added-mass coefficient C_A of the coupling
  std::string lift = "none";              // lift law: "none", "saffman_mei"
  // The fluid force on particles in the bed (touching a wall or another particle): "free" (the
  // drag law, as in suspension) or "plug" (the seed paper's plug model, coupling/plug_model.hpp).
  std::string bed_drag = "free";
  PlugModel plug;
  bool fluid_acceleration = false;        // the water's Du/Dt in the added-mass and Tchen forces
  // fluid_force_update = "auto": the FluidAtParticles::hold_below of the coupling (0 otherwise).
  double fluid_hold_below = 0.0;
  // The LES's unresolved velocity on the particles (coupling/sgs_dispersion.hpp): "none",
  // "white" or "langevin", with the Langevin model's C_T (T_L = C_T k / eps_sgs) and Csanady's beta.
  std::string sgs_dispersion = "none";
  double sgs_time_scale = 0.635, sgs_crossing = 1.0;
  // The transfer kernel's width (coupling/kernel_filter.hpp), m: the FWHM of the diffusion
  // filter after the trilinear deposit; 0: the trilinear deposit alone.
  double kernel_width = 0.0;
  // The volume-filtered equations (two- and four-way): the fluid fraction enters the water's
  // continuity and its exchange term, and the particles feel the water's pressure gradient.
  bool volume_filtered = false;
  // One bed with the eroding Eulerian classes (coupling/shared_bed.hpp): particles.join_bed and
  // a class with erosion and an injector.
  bool join_bed = false;
  Vec3 body_force{0, 0, 0};  // domain.body_force: the mean pressure gradient the particles feel too
};

// Reads and validates doc's [particles] against the flow configuration c (parse_config(doc)
// first), writing defaults back; throws ConfigError naming key, value and what is allowed.
FlowParticles read_flow_particles(toml::table& doc, const Config& c);

// Why the px x pz process grid cannot hold the particles' halo ("" when it can): every block of
// a split or periodic axis must be at least the interaction cut-off (2 r_max + skin) wide, so
// that ghosts come from the neighbouring block alone, and a periodic axis over one block twice
// that, so that a particle meets one image of another at most.
std::string check_particle_halo(const FlowParticles& fp, const Grid& g, const Config& c, int px, int pz);

// The automatic process grid of a flow case with particles (grid.ranks not given): among the
// px x pz = size grids that the flow and the particles' halo accept, the one whose blocks share
// the injection regions among the most ranks (where the particles enter and, in a channel, settle),
// and among those the flow's automatic choice (auto_process_grid) or the cheapest halo. The
// particle channel's inflow on x_lo then splits the span, not x, which left every particle on
// one rank.
void particle_process_grid(const FlowParticles& fp, const Grid& g, const Config& c, int size, int& px, int& pz);

// The DEM on the fluid's partition, its injectors added (communicator: a duplicate of the
// Decomp's, owned by the returned holder).
struct ParticleSystem {
  MPI_Comm comm = MPI_COMM_NULL;
  std::unique_ptr<DemSystem> dem;
  FlowParticles setup;
  // Two-way coupling: the particles' force on the water over the fluid step, per unit mass of
  // water at each velocity node (m/s2), on the fluid's layout; gathered during the DEM sub-steps
  // (first as momentum, kg m/s), finished by finish_particle_source, added to the momentum
  // tendencies by advance() (solver/step.cpp), cleared by the next DEM advance.
  bool two_way = false;
  Field su, sv, sw;
  // Dense-bed drag (drag = "gidaspow"): the particles' volume fraction, formed at the start of
  // each fluid step by start_particle_source, read at the particles by the drag.
  bool dense = false;
  Field eps_p;
  // The volume-filtered equations (FlowParticles::volume_filtered): the fluid fraction the water
  // steps with (at the end of the fluid step, where the DEM advance has put the particles) and
  // its rate of change over the step, which the projection reads (flow/projection.hpp); the
  // pressure gradient the particles feel, per unit density and over the fluid fraction, on the
  // cell centres.
  FluidFraction fraction;
  Field eps_p_end;
  long eps_p_end_step = -1;  // the DEM step count at which eps_p_end was formed (-1: not yet)
  Field grad_p[3];
  long floored_cells = 0;  // the most cells in one step whose fluid fraction was held at the floor
  // Lift and the fluid-acceleration force: the water's vorticity and Du/Dt at the cell centres,
  // formed by start_particle_source.
  FluidKinematics kinematics;
  Field scratch;  // a cell-centred work field (exchange_dt_limit)
  // The water as the particles see it (couple_to_fluid), for the Langevin dispersion's update at
  // the end of each fluid step's DEM advance (finish_particle_source).
  FluidAtParticles fluid;
  // The transfer kernel: the diffusion filter's variance per axis (m^2; 0: the trilinear deposit
  // alone) and its work field.
  double kernel_variance = 0.0;
  Field kernel_scratch;
  // The particles at rest as part of the eroding classes' bed (FlowParticles::join_bed; bins
  // empty otherwise), gathered by the fluid step (solver/step.cpp).
  SharedBed bed;
  ParticleSystem() = default;
  ParticleSystem(const ParticleSystem&) = delete;
  ParticleSystem& operator=(const ParticleSystem&) = delete;
  ~ParticleSystem();
};
std::unique_ptr<ParticleSystem> make_flow_particles(const FlowParticles& fp, const Decomp& d, const Grid& g);

// With coupling "one_way" or "two_way", makes the fluid act on the particles: drag towards the
// velocity of st.u, v, w (read at every DEM force evaluation, so they must hold the fluid at the
// start of the fluid step while the DEM sub-steps run), buoyancy; rho and mu of the water. With
// "two_way" the drag's reaction is gathered into ps.su, sv, sw.
void couple_to_fluid(ParticleSystem& ps, const Grid& g, const Decomp& d, const FlowState& st, double rho, double mu);
// Before the DEM advance of a fluid step: the particles' volume fraction (dense-bed drag; through
// the transfer kernel), and clears the reaction fields (two-way coupling). Collective.
// With the volume-filtered equations it also takes the water's pressure gradient (the kinematic
// pressure p of the last step, with the body force) for the pressure-gradient force; with lift
// or the fluid-acceleration force the water's vorticity and Du/Dt (ps.kinematics).
void start_particle_source(ParticleSystem& ps, const Grid& g, const Decomp& d, const Field& p);
// After it: advances the particles' Langevin sub-grid velocity over the step (sgs_dispersion =
// "langevin"); hands the reaction gathered in ghost nodes to their owners (reverse_halo_sum),
// turns momentum into acceleration: / (rho * node volume * dt), smooths it with the transfer
// kernel, and with the volume-filtered equations divides it by the fluid fraction at the end of
// the step, which it forms (through the kernel) with its rate of change for the projection.
void finish_particle_source(ParticleSystem& ps, const Grid& g, const Decomp& d, double rho, double dt);

// The largest outer step with which no particle moves more than half the smallest cell
// (DESIGN: the particle CFL), from the current velocities (global); infinity without particles.
double particle_dt_limit(const DemSystem& dem, const Grid& g);

// Two-way coupling: the largest fluid step with which the drag's reaction, held over the step,
// stays stable in every cell: dt <= 1 / K_max, K = sum over a cell's particles of m rate /
// inertia (their drag per unit slip) / (rho eps V_cell), the rate at which the water's slip
// relaxes (collective; infinity without two-way coupling).
double exchange_dt_limit(ParticleSystem& ps, const Grid& g, const Decomp& d, double rho);

}  // namespace turbid
