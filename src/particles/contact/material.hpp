#pragma once
// Elastic properties of particle and wall materials and the effective (pair) constants of
// Hertz-Mindlin theory for two unequal spheres (Johnson 1985, ch. 4 and 7; seed paper eq. 23-30):
//   1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j         effective modulus
//   1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j,  G = E / (2 (1 + nu))
//   1/R* = 1/R_i + 1/R_j,   1/m* = 1/m_i + 1/m_j        (a wall: R_j, m_j -> infinity)
// With equal spheres these give the paper's eq. 24 and 29; with a rigid wall eq. 25 and 30.
#include <limits>
#include <string>

namespace turbid {

struct Material {
  std::string name = "default";
  double density = 2650;         // kg/m3
  double youngs_modulus = 5e6;   // Pa (reduced on purpose for a feasible DEM step, DESIGN.md)
  double poisson_ratio = 0.45;
  bool rigid = false;            // walls only: infinite stiffness
  bool fixed = false;            // particles only: held in place (a packed bed, an obstacle)
  double shear_modulus() const { return youngs_modulus / (2 * (1 + poisson_ratio)); }
  // Compliance terms entering E* and G*; a rigid body contributes nothing.
  double normal_compliance() const { return rigid ? 0.0 : (1 - poisson_ratio * poisson_ratio) / youngs_modulus; }
  double shear_compliance() const { return rigid ? 0.0 : (2 - poisson_ratio) / shear_modulus(); }
};

inline double effective_modulus(const Material& a, const Material& b) {
  return 1.0 / (a.normal_compliance() + b.normal_compliance());
}
inline double effective_shear_modulus(const Material& a, const Material& b) {
  return 1.0 / (a.shear_compliance() + b.shear_compliance());
}

}  // namespace turbid
