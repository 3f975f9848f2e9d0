// Dynamic sub-grid Schmidt number of the reference paper (eqs. 5-7):
//   alpha_sgs = nu_sgs / Sc_sgs,
//   Sc_sgs    = 0.4 exp(-2.5 F_k) + 1,            (6)
//   F_k       = epsilon / (N k),                   (7a)  SGS turbulent Froude number
//   N^2       = -(g / rho) d rho / dy,             (7b)  y vertical, up
// with the SGS kinetic energy k and dissipation epsilon of the Smagorinsky model, taken from the
// one-equation (Yoshizawa) closure that the paper's code (OpenFOAM) uses for them:
//   nu_sgs = C_k Delta sqrt(k)   =>  k = (nu_sgs / (C_k Delta))^2,
//   epsilon = C_e k^(3/2) / Delta,
//   C_k = 0.094, C_e = 1.048      (Yoshizawa, A. (1986), "Statistical theory for compressible
//   turbulent shear flows, with the application to subgrid modeling", Phys. Fluids 29:2152-2164;
//   the constants are OpenFOAM's LES defaults for Smagorinsky/kEqn).
// Substituting: F_k = C_e sqrt(k) / (N Delta) = C_e nu_sgs / (C_k Delta^2 N).
//
// Limits: strong stratification or weak SGS turbulence (F_k -> 0) gives Sc_sgs -> 1.4, which
// damps SGS mixing of concentration; weak stratification (F_k -> infinity) gives Sc_sgs -> 1.
// Choice for N^2 <= 0 (neutral or unstably stratified, where N is not real): Sc_sgs = 1, the
// F_k -> infinity limit, which is continuous with N^2 -> 0+ (F_k grows as 1/N). Convective
// overturning is resolved mixing, not something the stratification correction should suppress.
// For nu_sgs = 0 with N^2 > 0 the formula gives 1.4; alpha_sgs is then 0 anyway.
#pragma once

#include <cmath>
#include <limits>

#include "core/fast_pow.hpp"

namespace turbid {

struct SgsSchmidtConstants {
  double c_k = 0.094;  // nu_sgs = C_k Delta sqrt(k)
  double c_e = 1.048;  // epsilon = C_e k^1.5 / Delta
};

// N^2 = -(g / rho_ref) d rho / dy; positive for stable stratification (density decreasing upward).
inline double buoyancy_frequency_squared(double g, double rho_ref, double drho_dy) { return -g / rho_ref * drho_dy; }

// SGS kinetic energy [m2/s2] from the SGS viscosity and the filter width.
inline double sgs_kinetic_energy(double nu_sgs, double delta, const SgsSchmidtConstants& c = {}) {
  const double s = nu_sgs / (c.c_k * delta);
  return s * s;
}

// SGS dissipation rate [m2/s3] from k and the filter width.
inline double sgs_dissipation(double k, double delta, const SgsSchmidtConstants& c = {}) {
  return c.c_e * k * std::sqrt(k) / delta;
}

// F_k = epsilon / (N k) (eq. 7a); +infinity for N^2 <= 0 (see the header note).
inline double sgs_froude_number(double nu_sgs, double delta, double n2, const SgsSchmidtConstants& c = {}) {
  if (!(n2 > 0.0)) return std::numeric_limits<double>::infinity();
  if (!(nu_sgs > 0.0)) return 0.0;
  return c.c_e * nu_sgs / (c.c_k * delta * delta * std::sqrt(n2));
}

// Sc_sgs (eq. 6), in [1, 1.4]. Written with selects only and the vectorisable exp of
// core/fast_pow.hpp, since it is evaluated at every cell once per step; the same values as
// 0.4 exp(-2.5 sgs_froude_number()) + 1 (to the last bit or two of the exp, tested).
inline double dynamic_sgs_schmidt(double nu_sgs, double delta, double n2, const SgsSchmidtConstants& c = {}) {
  const bool stable = n2 > 0.0;
  const double f = c.c_e * (nu_sgs > 0.0 ? nu_sgs : 0.0) / (c.c_k * delta * delta * std::sqrt(stable ? n2 : 1.0));
  const double sc = 0.4 * exp_nonpositive(-2.5 * f) + 1.0;
  return stable ? sc : 1.0;
}

// True only where dynamic_sgs_schmidt() is exactly 1: N^2 <= 0, or F_k >= 14.5, where
// 0.4 exp(-2.5 F_k) <= 7.1e-17 is below half an ulp of 1, so that the sum rounds to 1. Written
// without the square root (F_k >= 14.5 <=> (C_e nu / (14.5 C_k Delta^2))^2 >= N^2) and with
// selects only, so that a row of cells can be tested before the costly formula is evaluated
// (above a current, in clear water, the whole row gives 1). A subnormal N^2 gives false (the
// comparison would not be exact there), and the formula decides.
inline bool sgs_schmidt_is_one(double nu_sgs, double delta, double n2, const SgsSchmidtConstants& c = {}) {
  const double q = c.c_e * nu_sgs * (1.0 / (14.5 * c.c_k * delta * delta));
  // (bitwise, not short-circuit: the test is a select per cell, and a row's loop vectorises)
  const bool not_stable = !(n2 > 0.0);
  return not_stable | ((nu_sgs > 0.0) & (n2 >= std::numeric_limits<double>::min()) & (q * q >= n2));
}

}  // namespace turbid
