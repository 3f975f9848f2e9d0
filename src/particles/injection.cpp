#include "particles/injection.hpp"

#include <cmath>
#include <numbers>

#include "particles/particle_store.hpp"

namespace turbid {

Injector::Injector(InjectorSpec s) : spec_(std::move(s)), rng_(spec_.seed), next_batch_(spec_.start) {}

double Injector::simulated_radius(double d) const {
  return spec_.parcel_diameter > 0 ? 0.5 * spec_.parcel_diameter : 0.5 * d * std::cbrt(spec_.parcel);
}

double Injector::weight(double d) const {
  if (spec_.parcel_diameter > 0) {
    const double q = spec_.parcel_diameter / d;
    return q * q * q;
  }
  return spec_.parcel;
}

double Injector::max_simulated_diameter() const { return 2.0 * simulated_radius(max_diameter(spec_.size)); }

Vec3 Injector::random_position(double r) {
  // Keep the sphere inside the region in every direction with a non-zero extent.
  Vec3 x;
  for (int k = 0; k < 3; ++k) {
    const double a = spec_.lo[k], b = spec_.hi[k];
    if (b - a > 2 * r) x[k] = rng_.uniform(a + r, b - r);
    else x[k] = 0.5 * (a + b);
    if (spec_.inset && a == b) x[k] += spec_.velocity[k] < 0 ? -r : r;
  }
  return x;
}

std::vector<Candidate> Injector::due(double t_prev, double t) {
  std::vector<Candidate> out;
  auto draw = [&] {
    // Equal parcels: the mass-weighted distribution.
    const double d = spec_.parcel_diameter > 0 ? sample_mass_weighted(spec_.size, rng_) : sample_diameter(spec_.size, rng_);
    out.push_back({simulated_radius(d), spec_.velocity, static_cast<float>(weight(d))});
    return d;
  };
  if (spec_.count > 0) {
    if (!done_once_ && spec_.start <= t) {
      done_once_ = true;
      for (long k = 0; k < spec_.count; ++k) draw();
    }
    return out;
  }
  (void)t_prev;
  while (next_batch_ <= t && next_batch_ <= spec_.stop) {
    owed_number_ += spec_.number_rate * spec_.interval;
    owed_mass_ += spec_.mass_rate * spec_.interval;
    while (owed_number_ >= 1) {
      draw();
      owed_number_ -= 1;
    }
    while (spec_.mass_rate > 0 && owed_mass_ > 0) {
      const double d = draw();
      owed_mass_ -= weight(d) * sphere_mass(0.5 * d, spec_.density);
    }
    next_batch_ += spec_.interval;
  }
  return out;
}

}  // namespace turbid
