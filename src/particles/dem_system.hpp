#pragma once
// DemSystem: the Lagrangian soft-sphere DEM on its own, ready to be driven by the fluid.
//
// One step (seed paper eq. 10-14), velocity Verlet by default:
//   v += dt/2 a, w += dt/2 alpha, x += dt v            (kick, drift)
//   inject due particles; if any particle moved more than skin/2 since the last list build:
//     rebuild (collect contact records, remove escaped particles, migrate, sort by cell,
//     ghosts, pair and wall lists, restore history); else refresh the ghosts
//   forces: contacts (+ external forces from the caller, e.g. drag), a = F/m + g, alpha = T/I
//   v += dt/2 a, w += dt/2 alpha                       (kick)
// The paper's explicit Euler (eq. 12-14: v += dt a, x += dt v) is the same sequence with the
// whole kick before the drift. advance(dt_outer) sub-cycles DEM steps inside an outer step.
//
// Coupling: advance() takes a callback that adds external forces to p.force[i], i < n_local,
// after the contact forces of every sub-step; particles() exposes positions and velocities.
#include <mpi.h>

#include <array>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "particles/contact/contact_law.hpp"
#include "particles/contact_forces.hpp"
#include "particles/history.hpp"
#include "particles/injection.hpp"
#include "particles/migration.hpp"
#include "particles/neighbor_list.hpp"

namespace turbid {

enum class Integrator { velocity_verlet, euler };

struct DemSettings {
  Vec3 box_lo{0, 0, 0}, box_hi{0.1, 0.2, 0.1};
  // x-, x+, y-, y+, z-, z+: a wall, or open (a particle crossing it leaves the box, counted per
  // face). A periodic axis (DemPartition) has neither.
  std::array<bool, 6> face_is_wall{true, true, true, true, true, true};
  Vec3 gravity{0, -9.81, 0};
  double dt = 1e-5;
  Integrator integrator = Integrator::velocity_verlet;
  double skin = 2e-4;                    // Verlet-list skin (m)
  std::vector<Material> materials{Material{}};
  Material wall_material{};
  ContactModel model{};
  InteractionProps particle_props{}, wall_props{};
  std::vector<PlaneWall> patches;
  int px = 0, pz = 0;                    // process grid (0: automatic)
  bool particle_contacts = true;         // false: particles touch walls only, not each other
  // true: the water's forces (DemSystem::set_fluid's hook) at every force evaluation; false: once
  // per advance() (an outer, fluid step) and after each list build, held over the sub-steps.
  bool fluid_every_step = true;
};

// What the fluid does to each local particle over the next kick (filled by the coupling, see
// DemSystem::set_fluid): the particle relaxes towards the fluid velocity u_fluid at the rate
// `rate` (drag force / (m |slip|), 1/s, frozen over the kick) and feels the extra acceleration
// `accel` (buoyancy, pressure gradient) and `coupled` (empty: none; the other forces of the
// water per unit mass, lift and the water's acceleration in the added-mass force); `inertia`
// (empty: 1) scales all accelerations for the added mass of the water the particle drags along,
// m / (m + C_A m_fluid). A kick of length h then solves
//   dv/dt = inertia (a + coupled) + rate (u_fluid - v),   a = F_contact/m + g + accel
// (rate includes the inertia factor) exactly for constant a, coupled, u_fluid and rate:
// v -> w + (v - w) exp(-rate h), w = u_fluid + inertia (a + coupled) / rate, so a stiff drag
// (rate h >> 1) is stable and the terminal velocity w is exact.
// The water's force on each particle besides `accel` (drag, added mass, `coupled`) over the kicks
// since the last hand-over has the impulse m (v_after - v_before - h a) (kg m/s), the water's
// reaction its negative (two-way coupling, DemSystem::set_fluid's reaction hook); `impulse`
// gathers it per unit mass over the kicks and holds the impulse itself when the hook gets it.
// Set by the DEM before each call of the hook: refresh_only is true where the arrays already
// hold this outer step's entries for the same particles (an evaluation at a later sub-step of
// the same advance(), no list build or insertion since), so the hook may keep the entries of
// particles it judges need no new ones; outer_step is the advance()'s length (s).
struct FluidRelaxation {
  std::vector<Vec3> u_fluid, accel;
  std::vector<double> rate, inertia;
  std::vector<Vec3> impulse;
  std::vector<Vec3> coupled;
  bool refresh_only = false;
  double outer_step = 0;
  std::vector<uint32_t> refresh{};  // the hook's own: the particles a refresh_only call evaluates
};

struct DemTotals {  // global over ranks
  long particles = 0;
  double kinetic_energy = 0;     // translational, J
  double rotational_energy = 0;  // J
  double potential_energy = 0;   // -m g.x, J
  long contacts = 0, wall_contacts = 0;
  double max_overlap_ratio = 0;  // max delta / R
  long injected = 0, removed = 0, unplaced = 0, rebuilds = 0;
  double removed_mass = 0;                  // kg of the removed particles (parcels: real mass)
  std::array<long, 6> removed_by_face{};    // particles that left through each face
  double mass = 0;                          // kg in the domain
  Vec3 mean_velocity;                       // mass-weighted mean velocity, m/s
};

struct DemMemory {  // bytes per local particle, averaged over ranks
  double storage = 0;   // particle arrays (ParticleStore::bytes_per_particle), ghosts included
  double lists = 0;     // pair and wall lists, cell bins
  double history = 0;   // tangential history (24 B per list entry) and contact records
};

class DemSystem {
 public:
  using ExternalForce = std::function<void(ParticleStore&)>;
  // Fills the FluidRelaxation of the local particles (arrays sized n_local) from their current
  // positions and velocities; called wherever the contact forces are evaluated.
  using FluidHook = std::function<void(const ParticleStore&, FluidRelaxation&)>;
  // Takes the drag impulses of the local particles (two-way coupling), at their current
  // positions, before every list build and at the end of advance(); they are then zeroed.
  using ReactionHook = std::function<void(const ParticleStore&, const std::vector<Vec3>& impulse)>;

  DemSystem(MPI_Comm comm, DemSettings s);
  // On a given partition (a flow case: the fluid's column blocks and periodic axes).
  DemSystem(DemPartition part, DemSettings s);
  void add_injector(const InjectorSpec& spec);
  // Places candidates without overlap (same result on every rank); returns how many fit.
  size_t insert(Injector& inj, const std::vector<Candidate>& cands);
  // Adds one particle directly (tests, restart); every rank must call it with the same data.
  void add_particle(double radius, int material, const Vec3& x, const Vec3& v, const Vec3& w = {});

  // Injects what is due at the current time and computes the forces (collective). The external
  // forces evaluated at the end of a step are those of the next step's first half kick, so pass
  // the same callback here as to advance().
  void initialize(const ExternalForce& ext = {});
  void step(double dt, const ExternalForce& ext = {});
  // n steps of dt (the same as n calls of step, with the kicks between steps fused).
  void advance_steps(long n, double dt, const ExternalForce& ext = {});
  void advance(double dt_outer, const ExternalForce& ext = {});

  // Checkpoint. write_state writes this rank's whole state between steps: counters, injectors,
  // particles with their ghosts, forces and the position of the last build, the pair and wall
  // lists with their tangential history, the ghost plan, and the open contacts as records. The
  // run goes on untouched. read_state reads the files of all ranks of the run that wrote them:
  // on the same rank count a rank takes back exactly its own state, so the restarted run
  // repeats the uninterrupted one bit for bit; on another rank count each rank keeps the
  // particles it owns with their contacts' records and builds new lists (the counters of
  // removed particles go to rank 0). Throws std::runtime_error on a file that does not fit.
  void write_state(std::ostream& out) const;
  void read_state(const std::vector<std::string>& files);

  // Lets the fluid act on the particles (one-way or two-way coupling); an empty hook: none.
  void set_fluid(FluidHook hook, ReactionHook reaction = {}) {
    fluid_hook_ = std::move(hook);
    reaction_hook_ = std::move(reaction);
    forces_valid_ = false;
    fluid_current_ = false;
  }
  const FluidRelaxation& fluid() const { return fluid_; }

  DemTotals totals() const;  // collective
  DemMemory memory() const;  // collective
  const ParticleStore& particles() const { return p_; }
  ParticleStore& particles() { return p_; }
  const DemSettings& settings() const { return s_; }
  const DemPartition& partition() const { return part_; }
  double time() const { return t_; }
  long steps() const { return steps_; }
  const std::vector<PlaneWall>& walls() const { return walls_; }
  // Size bins for the particle budget (edges of the real diameter, m, increasing; set before
  // the first step): the real mass injected into and removed from the domain per bin, on this
  // rank (particles outside the edges count in no bin). size_bin: the bin of local particle i, or
  // -1.
  void set_size_bins(std::vector<double> edges);
  const std::vector<double>& size_bin_edges() const { return bin_edges_; }
  int size_bin(size_t i) const;
  const std::vector<double>& injected_mass_by_bin() const { return injected_by_bin_; }
  const std::vector<double>& removed_mass_by_bin() const { return removed_by_bin_; }
  // Which local particles touch a wall or another particle (overlap > 0 at the last force
  // evaluation).
  std::vector<uint8_t> in_contact() const;
  const ContactTable& contact_table() const { return table_; }
  double max_radius() const { return r_max_; }

 private:
  void rebuild();
  void forces(double dt, const ExternalForce& ext);
  void kick(double h);
  void ensure_forces(const ExternalForce& ext);
  double kick_drift(double h, double dt);  // returns the largest squared move since the build
  void finish_step(double dt, double moved2, const ExternalForce& ext);
  void remove_escaped();
  void detach_lists();

  DemSettings s_;
  DemPartition part_;
  ContactTable table_;
  std::vector<PlaneWall> walls_;
  std::vector<Injector> injectors_;
  ParticleStore p_;
  PairList pairs_;
  WallList wall_list_;
  ContactRecords records_;  // contacts that migrated in
  HistorySnapshot history_;
  GhostPlan ghosts_;
  CellGrid grid_;
  CellBins bins_;
  ContactStats stats_;
  double t_ = 0, r_max_ = 0;
  double outer_step_ = 0;  // the length of the advance() under way (0: outside one)
  long steps_ = 0, next_id_ = 0, injected_ = 0, removed_ = 0, unplaced_ = 0, rebuilds_ = 0;
  std::array<long, 6> removed_by_face_{};
  double removed_mass_ = 0;
  std::vector<double> bin_edges_, injected_by_bin_, removed_by_bin_;
  ContactRecords restart_records_;  // contact history read from a checkpoint, for the next build
  FluidHook fluid_hook_;
  ReactionHook reaction_hook_;
  void hand_over_impulses();
  double kick_with_fixed(double h, double dt, bool drift);
  FluidRelaxation fluid_;
  std::vector<char> fixed_material_;  // per material: its particles are held in place
  bool has_fixed_ = false;
  bool lists_valid_ = false, forces_valid_ = false, rebuild_due_ = true;
  bool fluid_current_ = false;  // fluid_ holds this outer step's forces (fluid_every_step = false)
};

}  // namespace turbid
