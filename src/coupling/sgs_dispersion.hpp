#pragma once
// Sub-grid dispersion: the part of the water's velocity the LES does not resolve, as the
// particles see it (particles.sgs_dispersion; docs/dem.md). The resolved velocity at a particle
// gets an unresolved part u' whose variance per component is 2k/3, k the sub-grid kinetic energy
// of the eddy-viscosity closure,
//   nu_t = C_k Delta sqrt(k)  ->  k = (nu_t / (C_k Delta))^2,   eps_sgs = C_eps k^(3/2) / Delta
// (Yoshizawa 1986; C_k = 0.094, C_eps = 1.048), Delta = (dx dy dz)^(1/3) at the particle.
//   "white":    u' = sqrt(2k/3) xi, xi a standard normal vector drawn afresh each fluid step (no
//               memory: the limit T_L << dt of the Langevin model).
//   "langevin": an Ornstein-Uhlenbeck process per particle, du' = -u'/T dt + sqrt(4k / (3T)) dW,
//               advanced once per fluid step by its exact solution
//                 u'_{n+1} = u'_n exp(-dt/T) + sqrt(2k/3 (1 - exp(-2 dt/T))) xi,
//               so the stationary variance is 2k/3 and the autocorrelation exp(-tau/T) for any dt.
//               The Lagrangian time scale of the sub-grid motion is
//                 T_L = C_T k / eps_sgs = C_T Delta / (C_eps sqrt(k)),
//               C_T = 4 / (3 C_0) = 0.635 for Kolmogorov's Lagrangian constant C_0 = 2.1 (the OU
//               structure function 2 sigma^2 tau / T must be C_0 eps tau; Pope 2000, sec. 12.3).
//               Crossing trajectories (Csanady 1963, J. Atmos. Sci. 20:201): a particle that slips
//               through the eddies at |u_s| decorrelates sooner, along the slip and, twice as
//               strongly, across it (in isotropic turbulence the transverse Eulerian integral
//               scale is half the longitudinal one):
//                 T_par = T_L / sqrt(1 + (beta |u_s| / sigma)^2),
//                 T_perp = T_L / sqrt(1 + (2 beta |u_s| / sigma)^2),   sigma = sqrt(2k/3),
//               with u_s = u_f + u' - v_p the slip against the water the particle sees and beta
//               the ratio of the Lagrangian to the Eulerian time scale (sgs_crossing). The update
//               applies the exact solution with T_par to the component along u_s and with T_perp
//               to the rest; it keeps an isotropic variance 2k/3 stationary whatever u_s does.
//               No drift correction for inhomogeneous k (the well-mixed condition, Thomson 1987):
//               where k varies over a particle's path, u' relaxes to the local variance over T.
// The random numbers are a hash of the particle's id and the fluid step (the same on any rank
// layout and after a restart); the Langevin state u' is ParticleStore::sgs_velocity, which
// migrates with the particle and is in the checkpoint. A particle whose u' is exactly zero (just
// injected, or coming from water with k = 0) takes a draw from the stationary distribution.
#include <cstdint>

#include "coupling/fluid_forces.hpp"

namespace turbid {

inline constexpr double kYoshizawaCk = 0.094, kYoshizawaCeps = 1.048;

struct LangevinDispersion {
  double time_scale = 0.635;  // C_T in T_L = C_T k / eps_sgs
  double crossing = 1.0;      // beta of the crossing-trajectory effect (0: none)
};

// The sub-grid energy k (m2/s2) and filter width Delta (m) at x, from f.nu_t (ghosts valid).
struct SubgridEnergy {
  double k = 0, delta = 0;
};
SubgridEnergy subgrid_energy(const FluidAtParticles& f, const Vec3& x);

// Three independent standard normal numbers of particle `id` at fluid step `step` (the z one is
// drawn in 2-D too, so that a case's x and y draws do not depend on nz).
Vec3 standard_normals(int64_t id, long step);

// The "white" model's u' at particle id at x for fluid step `step`.
Vec3 white_sgs_velocity(const FluidAtParticles& f, const Vec3& x, int64_t id, long step);

// The Lagrangian time scales along and across the slip for energy k, width delta and slip speed s.
struct LagrangianTimes {
  double along = 0, across = 0;
};
LagrangianTimes lagrangian_times(const LangevinDispersion& m, double k, double delta, double slip);

// The exact Ornstein-Uhlenbeck step of one particle's u' over dt: variance sigma2 per component,
// time scales t along the unit vector e (any vector when t.along == t.across) and across it, xi
// standard normal.
Vec3 langevin_step(const Vec3& u, const Vec3& xi, double sigma2, const LagrangianTimes& t, const Vec3& e, double dt);

// Advances p.sgs_velocity of the local particles over the fluid step dt just taken, with k and the
// slip at their current positions (f: the water of the step, f.nu_t and f.step set). In 2-D
// (nz = 1) the z component stays zero.
void advance_langevin(const FluidAtParticles& f, const LangevinDispersion& m, ParticleStore& p, double dt);

}  // namespace turbid
