#pragma once
// Particle storage, structure of arrays: one contiguous array per property. Local (owned)
// particles occupy [0, n_local); ghost copies of neighbouring ranks' particles follow in
// [n_local, n_total) and carry only what the contact kernel reads (id, radius, mass, material,
// position, velocity, spin). Derived per-particle constants (1/m, 1/I) are stored to keep
// divisions out of the integrator.
//
// Bytes per particle: id 8, radius 8, inv_mass 8, inv_inertia 8, pos/vel/omega/force/torque
// 5 x 24, pos at the last neighbour build 24, injection time 8, material 4, parcel weight 4,
// sub-grid velocity 24 = 216, plus the neighbour list (4 bytes an entry + 4 offset) and contact history (24 bytes
// a neighbour entry).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "particles/vec3.hpp"

namespace turbid {

struct ParticleStore {
  std::vector<int64_t> id;
  std::vector<double> radius;
  std::vector<double> inv_mass;
  std::vector<double> inv_inertia;
  std::vector<Vec3> pos, vel, omega;
  std::vector<Vec3> force, torque;
  std::vector<Vec3> pos_at_build;  // for the neighbour-list skin criterion
  std::vector<double> t_inject;    // time of injection (age = t - t_inject)
  std::vector<int32_t> material;
  std::vector<float> weight;       // real particles per computational parcel (1 = no parcel)
  // The unresolved water velocity the particle sees (particles.sgs_dispersion = "langevin",
  // coupling/sgs_dispersion.hpp): per-particle state of its Langevin model, zero otherwise.
  std::vector<Vec3> sgs_velocity;
  size_t n_local = 0;

  size_t n_total() const { return id.size(); }
  void resize(size_t n);
  // Appends one particle (local if called before any ghost exists). density: kg/m3.
  size_t add(int64_t pid, double r, double density, const Vec3& x, const Vec3& v, double t0,
             int32_t mat = 0, float w = 1.0f);
  double mass(size_t i) const { return 1.0 / inv_mass[i]; }
  // The diameter of one of the real particles a parcel stands for (weight 1: its own).
  double real_diameter(size_t i) const {
    return weight[i] == 1 ? 2.0 * radius[i] : 2.0 * radius[i] / std::cbrt(static_cast<double>(weight[i]));
  }
  double inertia(size_t i) const { return 1.0 / inv_inertia[i]; }
  // Copies particle src into slot dst (all properties).
  void copy(size_t dst, size_t src);
  // Reorders the first n_local particles: new slot k takes old particle order[k].
  void permute_local(const std::vector<uint32_t>& order);
  // Removes ghosts (keeps [0, n_local)).
  void drop_ghosts() { resize(n_local); }
  // Bytes of the arrays above for one particle.
  size_t bytes_per_particle() const;

  // Calls f on each per-particle array; resize, copy, permute_local and bytes_per_particle go
  // through it, so an array added here is handled by all of them.
  template <class F>
  void for_each_array(F&& f) { each_array(f, *this); }
  template <class F>
  void for_each_array(F&& f) const { each_array(f, *this); }
  // Copies particle src of another store into slot dst of this one (all properties).
  void copy_from(size_t dst, const ParticleStore& other, size_t src) {
    each_array([dst, src](auto& to, const auto& from) { to[dst] = from[src]; }, *this, other);
  }

 private:
  // f on the same array of each store in s.
  template <class F, class... Store>
  static void each_array(F&& f, Store&... s) {
    f(s.id...), f(s.radius...), f(s.inv_mass...), f(s.inv_inertia...), f(s.pos...), f(s.vel...), f(s.omega...);
    f(s.force...), f(s.torque...), f(s.pos_at_build...), f(s.t_inject...), f(s.material...), f(s.weight...);
    f(s.sgs_velocity...);
  }
};

// Mass and moment of inertia of a solid sphere.
inline double sphere_mass(double r, double density) { return density * 4.0 / 3.0 * std::numbers::pi * r * r * r; }
inline double sphere_inertia(double r, double density) { return 0.4 * sphere_mass(r, density) * r * r; }

}  // namespace turbid
