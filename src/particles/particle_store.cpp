#include "particles/particle_store.hpp"

#include <algorithm>
#include <type_traits>

namespace turbid {

void ParticleStore::resize(size_t n) {
  for_each_array([n](auto& v) { v.resize(n); });
  if (n_local > n) n_local = n;
}

size_t ParticleStore::add(int64_t pid, double r, double density, const Vec3& x, const Vec3& v, double t0,
                          int32_t mat, float w) {
  const size_t i = n_total();
  resize(i + 1);
  id[i] = pid;
  radius[i] = r;
  inv_mass[i] = 1.0 / sphere_mass(r, density);
  inv_inertia[i] = 1.0 / sphere_inertia(r, density);
  pos[i] = x;
  pos_at_build[i] = x;
  vel[i] = v;
  omega[i] = {};
  force[i] = {};
  torque[i] = {};
  t_inject[i] = t0;
  material[i] = mat;
  weight[i] = w;
  sgs_velocity[i] = {};
  if (n_local == i) n_local = i + 1;
  return i;
}

void ParticleStore::copy(size_t d, size_t s) {
  for_each_array([d, s](auto& v) { v[d] = v[s]; });
}

void ParticleStore::permute_local(const std::vector<uint32_t>& order) {
  for_each_array([&order](auto& v) {
    std::remove_reference_t<decltype(v)> tmp(order.size());
    for (size_t k = 0; k < order.size(); ++k) tmp[k] = v[order[k]];
    std::copy(tmp.begin(), tmp.end(), v.begin());
  });
}

size_t ParticleStore::bytes_per_particle() const {
  size_t bytes = 0;
  for_each_array([&bytes](const auto& v) { bytes += sizeof(v[0]); });
  return bytes;
}

}  // namespace turbid
