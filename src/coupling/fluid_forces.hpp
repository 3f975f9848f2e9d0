#pragma once
// The fluid's forces on the Lagrangian particles (one-way coupling, seed paper Part 2): the
// velocity of the fluid at each particle, interpolated from the staggered grid, the drag towards
// it and the buoyancy of the displaced water. Each local particle gets a FluidRelaxation entry
// (particles/dem_system.hpp) that the DEM's kicks integrate exactly over a sub-step:
//   (1 + C_A rho_f/rho_p) dv/dt = F_contact/m + g (1 - rho_f/rho_p) + (u_f - v) / tau_p,
//   1/tau_p = 18 mu f(Re_p) / (rho_p d^2),  Re_p = rho_f |u_f - v| d / mu,
// with f the drag law's correction of the Stokes drag 3 pi mu d |slip| (f = C_D Re / 24), d the
// real diameter (a parcel of N real particles, simulated with diameter N^(1/3) d, relaxes as one
// of them) and rho_p the particle density. Drag laws: Stokes (f = 1, eq. 8 of the seed paper) and
// Schiller & Naumann (1933) (f = 1 + 0.15 Re^0.687 below Re = 1000, C_D = 0.44 above; eq. 43),
// the laws of the Eulerian classes (sediment/settling.hpp).
// Added mass (coefficient C_A, 1/2 for a sphere): the particle accelerates with the water it
// drags along, m + C_A rho_f V; with still surroundings every acceleration is scaled by
// rho_p / (rho_p + C_A rho_f), which makes the Stokes relaxation time the seed paper's eq. 41,
// (2 rho_p + rho_f) d^2 / (36 mu) for C_A = 1/2.
// The water's acceleration (fluid_acceleration): the added-mass force is C_A rho_f V (Du/Dt -
// dv/dt), and the undisturbed flow's stresses push the particle with rho_f V Du/Dt (the
// fluid-acceleration or Tchen term; with gravity it is rho_f V (Du/Dt - g), whose -rho_f V g is
// the buoyancy above). Per unit particle mass they add (rho_f / rho_p)(1 + C_A) Du/Dt; with the
// volume-filtered equations the particles already feel the water's pressure gradient, which is
// the Tchen term's pressure part, so only (rho_f / rho_p) C_A Du/Dt is added. Du/Dt is formed on
// the cell centres at the start of each fluid step (FluidKinematics). The forces' reaction
// reaches the water with the drag's (two-way coupling).
// Lift (LiftLaw): Saffman-Mei, from the water's vorticity at the particle (FluidKinematics).
// Sub-grid dispersion (sgs_dispersion): the velocity the particle sees is the resolved one plus
// an unresolved part u' = sqrt(2 k / 3) xi, xi a standard normal vector drawn afresh each fluid
// step, k = (nu_t / (C_k Delta))^2 the SGS kinetic energy of the eddy-viscosity closure
// nu_t = C_k Delta sqrt(k) (Yoshizawa 1986, C_k = 0.094), Delta = (dx dy dz)^(1/3) at the
// particle. xi is a hash of the particle's id and the step: the same on any rank layout. The
// models ("white" above, "langevin" with a Lagrangian time scale): coupling/sgs_dispersion.hpp.
#include <functional>
#include <variant>

#include "core/field.hpp"
#include "core/grid.hpp"
#include "parallel/decomp.hpp"
#include "particles/dem_system.hpp"

namespace turbid {

// Each law: the correction f(Re, eps) of the Stokes drag of one particle, F = 3 pi mu d f (u - v),
// at particle Reynolds number Re = rho_f |u - v| d / mu and fluid fraction eps around it.
struct StokesDrag {
  double factor(double, double) const { return 1.0; }
};
struct SchillerNaumannDrag {  // an isolated sphere
  double factor(double re, double) const;
};
// Gidaspow (1994, Multiphase Flow and Fluidization, Academic Press), the dense-bed drag of
// DESIGN.md and the 3-D form of the seed paper's plug model (eq. 32-38): with the momentum
// exchange coefficient beta and F = beta V_p (u - v) / (1 - eps),
//   eps < 0.8: Ergun (1952):  beta = 150 (1 - eps)^2 mu / (eps d^2) + 1.75 (1 - eps) rho |u - v| / d,
//              f = 150 (1 - eps) / (18 eps) + 1.75 Re / 18;
//   eps >= 0.8: Wen & Yu (1966): beta = 3/4 C_D eps (1 - eps) rho |u - v| eps^-2.65 / d,
//              C_D = 24 / (eps Re) (1 + 0.15 (eps Re)^0.687) (0.44 above eps Re = 1000),
//              f = C_D eps Re / 24 eps^-2.65, which is Schiller-Naumann as eps -> 1.
// The fluid fraction is held at or above eps_min (the bed's loosest packing is near 0.36-0.4;
// below it the interpolated fraction reflects the kernel, not the packing).
struct GidaspowDrag {
  static constexpr double eps_switch = 0.8, eps_min = 0.3;
  double factor(double re, double eps) const;
};
// Wen & Yu (1966) at every fluid fraction (the dilute branch of Gidaspow).
struct WenYuDrag {
  double factor(double re, double eps) const;
};
// Di Felice (1994, Int. J. Multiphase Flow 20:153): F = 1/2 C_D rho_f (pi d^2 / 4) eps^2 |u - v|
// (u - v) eps^-chi, C_D = (0.63 + 4.8 / sqrt(Re_p))^2, Re_p = eps Re,
// chi = 3.7 - 0.65 exp(-(1.5 - log10 Re_p)^2 / 2); f = C_D Re eps^(2 - chi) / 24.
struct DiFeliceDrag {
  double factor(double re, double eps) const;
};
// Beetstra, van der Hoef & Kuipers (2007, AIChE J. 53:489), a fit to lattice-Boltzmann
// simulations of flow through fixed random arrays of equal spheres (solid fraction phi = 1 - eps
// from 0.1 to 0.6, Re_s up to 1000). With the superficial slip eps |u - v| and its Reynolds
// number Re_s = eps Re, the drag normalised by the Stokes drag at the superficial slip is
//   F(phi, Re_s) = F_drag / (3 pi mu d eps |u - v|)
//     = 10 phi / eps^2 + eps^2 (1 + 1.5 sqrt(phi))
//       + 0.413 Re_s / (24 eps^2) (1 / eps + 3 phi eps + 8.4 Re_s^-0.343) / (1 + 10^(3 phi) Re_s^-(1 + 4 phi) / 2),
// F_drag the force without the pressure-gradient part (-V grad p; the mean pressure gradient of
// an array carries n F_drag / eps), as the other laws here; so f = eps F(1 - eps, eps Re). Limits:
// f -> 1 (Stokes) as phi -> 0 and Re -> 0; at eps = 1 the single sphere's correction, 6 % below
// Schiller-Naumann at Re = 1-10 and 16 % above it at Re = 100. At low Re it drags more than Wen &
// Yu (the sqrt(phi) screening of a fixed array: at phi = 0.1, 2.19 against 1.32): a law for beds
// and packings; the hindered settling of a mobile suspension (Richardson-Zaki) is Wen & Yu's.
// The fluid fraction is held at or above eps_min like the others.
struct BeetstraDrag {
  double factor(double re, double eps) const;
};
using DragLaw = std::variant<StokesDrag, SchillerNaumannDrag, GidaspowDrag, WenYuDrag, DiFeliceDrag, BeetstraDrag>;

// Lift laws: the force on a particle slipping through a sheared flow, with the vorticity omega of
// the water at the particle.
struct NoLift {};
// Saffman (1965, J. Fluid Mech. 22:385; 1968 corrigendum) with Mei's (1992, Int. J. Multiphase
// Flow 18:145) correction for finite Reynolds number, as in the Saffman-Mei lift of
// Euler-Lagrange codes:
//   F_L = (6.46 / 4) d^2 sqrt(rho mu / |omega|) C ((u - v) x omega),
//   C = (1 - 0.3314 sqrt(beta)) exp(-Re_p / 10) + 0.3314 sqrt(beta)   (Re_p <= 40),
//   C = 0.0524 sqrt(beta Re_p)                                         (Re_p > 40),
//   beta = Re_omega / (2 Re_p), Re_omega = rho |omega| d^2 / mu, Re_p = rho |u - v| d / mu.
// (6.46 / 4 = 1.615: Saffman's 6.46 mu a^2 |u - v| sqrt(|omega| / nu) with the radius a = d / 2;
// C -> 1 as Re_p -> 0.) For a particle lagging behind the water in a shear flow the lift points
// to the faster side. Saffman's analysis needs Re_p << sqrt(Re_omega) << 1; Mei fitted C for
// 0.1 <= Re_p <= 100 and 0.005 <= beta <= 0.4.
struct SaffmanMeiLift {
  static double correction(double re_p, double re_omega);
  // The force (N) on one sphere of diameter d with slip u - v in vorticity omega.
  Vec3 force(double d, double rho, double mu, const Vec3& slip, const Vec3& omega) const;
};
using LiftLaw = std::variant<NoLift, SaffmanMeiLift>;

// The water's velocity gradients at the cell centres, formed at the start of each fluid step
// (update_fluid_kinematics) for the lift (vorticity) and the fluid-acceleration force (Du/Dt).
// From the cell-centre velocity uc (the mean of the two faces around a centre), with central
// differences between neighbouring centres (the ghost nodes carry the boundary conditions: a
// shear profile u = G y over a no-slip wall at y = 0 is differenced exactly):
//   omega = curl uc;   Du/Dt = (uc^n - uc^(n-1)) / (t^n - t^(n-1)) + (uc^n . grad) uc^n,
// the time derivative one fluid step behind (the particles step before the water), zero in the
// first step of a run or after a restart on another process grid (the checkpoint holds the
// previous velocity per rank, io/checkpoint.cpp). Ghosts filled as fill_centre_ghosts does.
struct FluidKinematics {
  const Field *u = nullptr, *v = nullptr, *w = nullptr;  // the water's velocity (ghosts valid)
  const double* time = nullptr;                         // the time of u, v, w
  bool vorticity_on = false, acceleration_on = false;
  Field vorticity[3], acceleration[3], previous[3];
  double previous_time = 0;
  bool has_previous = false;
};
// Allocates the fields k needs on the fluid's layout (u, v, w, time and the flags set first).
void allocate_fluid_kinematics(FluidKinematics& k, const Grid& g, const Decomp& d);
// Forms the vorticity and Du/Dt of the current velocity (collective).
void update_fluid_kinematics(FluidKinematics& k, const Grid& g, const Decomp& d);

// The fluid as the particles see it over one fluid step: velocity fields with valid ghosts (one
// layer around the block is enough), density, dynamic viscosity, gravity.
struct FluidAtParticles {
  const Grid* grid = nullptr;
  const Decomp* decomp = nullptr;
  const Field *u = nullptr, *v = nullptr, *w = nullptr;
  double rho = 998.2, mu = 1.002e-3;
  Vec3 gravity{0, -9.81, 0};
  DragLaw drag = SchillerNaumannDrag{};
  double added_mass = 0.5;  // C_A: the particle drags C_A times its volume of water along
  // At an evaluation with FluidRelaxation::refresh_only, a particle whose rate times the outer
  // step is below hold_below keeps its entries (0: every particle is evaluated anew).
  double hold_below = 0.0;
  // Sub-grid dispersion (null: none): the SGS viscosity at the cell centres (ghosts valid) and
  // the fluid step's number, which picks each particle's random sub-grid velocity.
  const Field* nu_t = nullptr;
  const long* step = nullptr;
  bool sgs_langevin = false;  // the particles carry their sub-grid velocity (ParticleStore::sgs_velocity)
  // The particles' volume fraction at the cell centres, ghosts valid (null: eps = 1 everywhere);
  // the dense-bed drag reads the fluid fraction 1 - eps_p at each particle from it.
  const Field* volume_fraction = nullptr;
  // The pressure-gradient force (volume-filtered equations; null: none): the water's kinematic
  // pressure gradient on the cell centres (ghosts valid), without the hydrostatic part, and the
  // body force that drives the flow (domain.body_force, a mean pressure gradient). The particle
  // then feels -(rho_f / rho_p) (g - body_force + grad p) per unit mass, the buoyancy included.
  const Field* grad_p = nullptr;  // three fields: x, y, z
  Vec3 body_force{0, 0, 0};
  // Lift (NoLift: none) from the water's vorticity at the cell centres (three fields, ghosts
  // valid), and the water's acceleration Du/Dt there for the added-mass and fluid-acceleration
  // forces (null: left out).
  LiftLaw lift = NoLift{};
  const Field* vorticity = nullptr;
  const Field* fluid_acceleration = nullptr;
};

// The fluid velocity at x (global coordinates, inside this rank's block or at most a cell beyond
// it): trilinear interpolation of each staggered component between its own nodes (u on x faces
// and at y, z centres; v on y faces; w on z faces), the stretched y included. At a wall the
// ghost nodes carry the boundary condition (no slip: zero at the wall).
Vec3 fluid_velocity_at(const FluidAtParticles& f, const Vec3& x);

// A cell-centred field (ghosts valid) at x, by the same trilinear interpolation.
double interpolate_centres(const FluidAtParticles& f, const Field& c, const Vec3& x);

// The unresolved (sub-grid) velocity at local particle i of p (sgs_dispersion), zero without.
Vec3 sgs_velocity(const FluidAtParticles& f, const ParticleStore& p, size_t i);

// Fills r (sized n_local) for the local particles of p.
void fluid_relaxation(const FluidAtParticles& f, const ParticleStore& p, FluidRelaxation& r);

// Two-way coupling: adds the water's reaction to the drag impulses of the local particles,
// -impulse (kg m/s), onto the staggered velocity nodes around each particle with the weights of
// fluid_velocity_at (so the transfer is the adjoint of the interpolation and conserves momentum
// exactly). Nodes on or beyond a wall or an open face take no share: their weight goes to the
// node inside. Ghost nodes of a neighbouring rank or a periodic image collect what falls there
// (reverse_halo_sum hands it on).
void deposit_reaction(const FluidAtParticles& f, const ParticleStore& p, const std::vector<Vec3>& impulse, Field& su,
                      Field& sv, Field& sw);

// The particles' volume fraction in each cell of this rank's block (collective): each particle's
// volume spread onto the cell centres around it with the interpolation's weights (centres
// beyond a wall or an open face give their share to the one inside), ghost contributions handed
// to their owners, divided by the cell volume; ghosts filled (the neighbour's cells, or the
// nearest cell beyond a wall or an open face). eps_p: a field of the fluid's layout.
void particle_volume_fraction(const Grid& g, const Decomp& d, const ParticleStore& p, Field& eps_p);
// The same spreading for any per-particle quantity q(i): its sum per unit volume of each cell.
void particle_density(const Grid& g, const Decomp& d, const ParticleStore& p, const std::function<double(size_t)>& q,
                      Field& density);

// Fills the ghosts of a cell-centred field of the fluid's layout whose owned cells are valid:
// the neighbour's cells across a rank or periodic face, the nearest owned cell beyond a wall or
// an open face (zero gradient). Collective.
void fill_centre_ghosts(const Grid& g, const Decomp& d, Field& c);

}  // namespace turbid
