#pragma once
// Contact laws, split as in LAMMPS GRANULAR into a normal part, a tangential part and a
// damping part. Each part is a small value type; the normal and tangential parts are template
// parameters of the pair kernel (particles/contact/pair_force.hpp), chosen once per step with
// std::visit. The damping part only turns the requested coefficient of restitution (or the
// paper's critical damping, eq. 31) into a dimensionless factor per material pair at set-up,
// so the hot loop does not depend on it.
//
// Table of models (TOML name -> type):
//   normal:     "hertz"       HertzNormal   F = 4/3 E* sqrt(R*) delta^1.5           (eq. 23-26)
//               "linear"      LinearNormal  F = k_n delta                           (eq. 15)
//   tangential: "mindlin"     MindlinTangential  k_t = 8 G* sqrt(R* delta), history, Coulomb
//                                                 limit mu |F_n|                     (eq. 16-20, 27-30)
//               "linear"      LinearTangential   k_t = ratio k_n, history, Coulomb limit
//               "none"        NoTangential (frictionless)
//   damping:    "restitution" RestitutionDamping  c = f(e) sqrt(m* S), f calibrated so that a
//                             binary collision rebounds with exactly e (see restitution.cpp)
//               "tsuji"       TsujiDamping  closed form of Tsuji et al. (1992) / Antypov & Elliott
//                             (2011): alpha = -sqrt(5) ln e / sqrt(ln^2 e + pi^2)
//               "critical"    CriticalDamping  eta = ratio * 2 sqrt(m* S)          (eq. 31)
//               "none"        NoDamping
// The damping force is c * (normal or tangential relative velocity), with S the contact
// stiffness dF/d(delta): S_n = 2 E* sqrt(R* delta) (Hertz) or k_n (linear), S_t = k_t.
#include <string>
#include <variant>
#include <vector>

#include "particles/contact/material.hpp"

namespace turbid {

struct HertzNormal {
  static constexpr const char* name = "hertz";
  static constexpr bool is_hertz = true;
};
struct LinearNormal {
  static constexpr const char* name = "linear";
  static constexpr bool is_hertz = false;
  double stiffness = 1e3;  // k_n, N/m
};
using NormalLaw = std::variant<HertzNormal, LinearNormal>;

struct MindlinTangential {
  static constexpr const char* name = "mindlin";
};
struct LinearTangential {
  static constexpr const char* name = "linear";
  double ratio = 2.0 / 7.0;  // k_t / k_n; 2/7 makes normal and tangential periods equal for spheres
};
struct NoTangential {
  static constexpr const char* name = "none";
};
using TangentialLaw = std::variant<MindlinTangential, LinearTangential, NoTangential>;

struct RestitutionDamping {
  static constexpr const char* name = "restitution";
};
struct TsujiDamping {
  static constexpr const char* name = "tsuji";
};
struct CriticalDamping {
  static constexpr const char* name = "critical";
  double ratio = 1.0;  // fraction of the critical damping of eq. 31
};
struct NoDamping {
  static constexpr const char* name = "none";
};
using DampingLaw = std::variant<RestitutionDamping, TsujiDamping, CriticalDamping, NoDamping>;

// Hertz: the dimensionless damping alpha in m x'' = -K x^1.5 - alpha sqrt(m K) x^0.25 x' that
// gives a rebound with restitution e (found by integrating the dimensionless equation; e depends
// on alpha alone). Linear: zeta = -ln e / sqrt(ln^2 e + pi^2), exact.
double hertz_alpha_for_restitution(double e);
double hertz_restitution_for_alpha(double alpha);
double tsuji_alpha(double e);
double linear_zeta(double e);

// Interaction constants of one material pair (particle-particle or particle-wall).
struct PairCoeffs {
  double e_star = 0;     // effective modulus E*
  double g_star = 0;     // effective shear modulus G*
  double friction = 0;   // Coulomb coefficient mu
  double damp_n = 0;     // c_n = damp_n sqrt(m* S_n)
  double damp_t = 0;     // c_t = damp_t sqrt(m* S_t)
  double k_n = 0;        // linear normal stiffness
  double k_t = 0;        // linear tangential stiffness
  double sqrt_mindlin_ratio = 0;  // sqrt(S_t / S_n) = sqrt(4 G* / E*) for Hertz-Mindlin
  double rolling = 0;    // rolling-resistance coefficient mu_r (0: none)
};

struct ContactModel {
  NormalLaw normal = HertzNormal{};
  TangentialLaw tangential = MindlinTangential{};
  DampingLaw damping = RestitutionDamping{};
};

// What a contact between a material pair does, independent of the kernel.
struct InteractionProps {
  double restitution = 0.5;
  double friction = 0.5;
  double rolling = 0.0;  // rolling resistance mu_r: a torque mu_r R* |F_n| against the relative spin
};

// Builds the constants of a pair from the model and the two materials.
PairCoeffs make_pair_coeffs(const ContactModel& m, const Material& a, const Material& b, const InteractionProps& p);

// The per-material-pair table used by the kernel: n_materials particle materials, one wall
// material. coeff(i, j) for particles, wall(i) for particle i against walls.
struct ContactTable {
  ContactModel model;
  int n_materials = 1;
  std::vector<PairCoeffs> pairs;  // n x n
  std::vector<PairCoeffs> walls;  // n
  const PairCoeffs& coeff(int i, int j) const { return pairs[static_cast<size_t>(i * n_materials + j)]; }
  const PairCoeffs& wall(int i) const { return walls[static_cast<size_t>(i)]; }
};
ContactTable make_contact_table(const ContactModel& m, const std::vector<Material>& mats, const Material& wall,
                                const InteractionProps& particle_props, const InteractionProps& wall_props);

// Names for the tables of models (for the config parser and the docs).
std::vector<std::string> normal_law_names();
std::vector<std::string> tangential_law_names();
std::vector<std::string> damping_law_names();

}  // namespace turbid
