#pragma once
// The seed paper's plug model for the fluid force on particles in a deposited bed (eq. 32-38,
// after Tsuji's plug-flow model of dense pneumatic conveying). The channel section is split
// into the bed (area A_d) and the particle-free flow above it (A_e); the pressure gradient is
// the same in both:
//   above the bed (Blasius, eq. 36-37):  dp/dx = (lambda / D_h) (rho / 2) U_e^2,
//                                        lambda = 0.3164 Re^-1/4, Re = U_e D_h / nu
//   in the bed (Ergun, eq. 33-35):       dp/dx = (4 zeta / d) (rho / 2) (U_d - V_s)^2,
//                                        zeta = (1 - eps) / (2 eps^3) (150 (1 - eps) / Re_d + 1.75)
//   continuity (eq. 38):                 A U = A_e U_e + A_d U_d
// and each of the N particles in a slice of the bed of length d (volume A_d d, solid volume
// (1 - eps) A_d d = N V_p) takes its share of the slice's pressure force (eq. 32):
//   F = dp/dx A_d d / N = dp/dx V_p / (1 - eps),
// along the flow above the bed. As built, in a resolved flow: U_e is the LES velocity at the
// particle, the flow just above the bed, and the bed is thin against the flow (A_d << A), so
// continuity gives U_e = U and the bed's own flow U_d (from Ergun at the same gradient, which
// plug_bed_velocity returns) does not enter the force. Below Re = 2300 the friction factor is
// the laminar 64 / Re (Blasius is for 4e3 < Re < 1e5).
#include <cstdint>
#include <vector>

#include "particles/dem_system.hpp"

namespace turbid {

struct PlugModel {
  double hydraulic_diameter = 0.3;  // D_h of the particle-free flow [m]
  double voidage = 0.4;             // eps of the deposited bed
};

// The pressure gradient [Pa/m] above the bed for a flow of speed u_e (m/s), water density rho and
// kinematic viscosity nu (eq. 36-37).
double plug_pressure_gradient(const PlugModel& m, double u_e, double rho, double nu);

// The force on one bed particle of solid volume v_p (eq. 32) in the flow u_e above the bed [N].
Vec3 plug_force(const PlugModel& m, const Vec3& u_e, double v_p, double rho, double nu);

// The bed's superficial slip velocity U_d - V_s [m/s] that the pressure gradient drives through
// a bed of grains of diameter d (eq. 33-35 solved for it).
double plug_bed_velocity(const PlugModel& m, double dpdx, double d, double rho, double nu);

// particles.bed_drag = "plug": the local particles in the bed (in_bed[i]: touching a wall or
// another particle) take the plug force instead of the drag towards the water: r.rate[i] = 0
// and the force, per unit mass, in r.coupled[i], whose reaction two-way coupling hands to the
// water. The water above the bed is r.u_fluid[i], the velocity the particle sees.
void apply_plug_model(const PlugModel& m, double rho, double nu, const std::vector<uint8_t>& in_bed,
                      const ParticleStore& p, FluidRelaxation& r);

}  // namespace turbid
