#pragma once
// Particle size distributions (diameters, m), sampled by inverse transform from a seeded
// generator so that every rank draws the same sequence.
//   fixed          d
//   uniform        d ~ U(d_min, d_max)
//   normal         d ~ N(mean, std) truncated to [d_min, d_max] (rejection)
//   rosin_rammler  F(d) = 1 - exp(-(d / d_63)^n) (Rosin & Rammler 1933), truncated to
//                  [d_min, d_max]; the paper's coarse fraction is 12-200 um. F is the fraction
//                  by number of grains (the default) or, with mass_basis, by mass (the sieve
//                  curve, Rosin and Rammler's own form): a grain of a mass-basis distribution is
//                  drawn from the number density F'(d) / d^3 by a tabulated inverse.
// sample_diameter draws a grain (number-weighted); sample_mass_weighted draws the diameter of a
// unit of mass (the grains of an equal-mass parcel): a mass-basis Rosin-Rammler by inverting F,
// the others by rejection from their number draws with acceptance (d / d_max)^3.
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <variant>
#include <vector>

namespace turbid {

// SplitMix64-seeded xoshiro256**: fast, portable, same stream on every platform.
class Rng {
 public:
  explicit Rng(uint64_t seed = 1);
  uint64_t next();
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  double normal();  // Box-Muller
  // The generator's whole state (checkpoints).
  std::array<uint64_t, 4> state() const { return {s_[0], s_[1], s_[2], s_[3]}; }
  void set_state(const std::array<uint64_t, 4>& s) { s_[0] = s[0], s_[1] = s[1], s_[2] = s[2], s_[3] = s[3]; }

 private:
  uint64_t s_[4];
};

struct FixedSize {
  double d = 1e-3;
  double sample(Rng&) const { return d; }
  double max() const { return d; }
};
struct UniformSize {
  double d_min = 1e-3, d_max = 2e-3;
  double sample(Rng& r) const { return r.uniform(d_min, d_max); }
  double max() const { return d_max; }
};
struct NormalSize {
  double mean = 1e-3, std = 1e-4, d_min = 5e-4, d_max = 1.5e-3;
  double sample(Rng& r) const;
  double max() const { return d_max; }
};
struct RosinRammlerSize {
  double d63 = 100e-6, spread = 2.0, d_min = 12e-6, d_max = 200e-6;
  bool mass_basis = false;
  double sample(Rng& r) const;       // a grain
  double sample_mass(Rng& r) const;  // a unit of mass (mass_basis only)
  double max() const { return d_max; }
  double cdf(double d) const { return 1 - std::exp(-std::pow(d / d63, spread)); }
  // The number distribution of a mass-basis one: ln d at kTable + 1 equal steps of its
  // cumulative number fraction (built by make_rosin_rammler).
  static constexpr int kTable = 4096;
  std::shared_ptr<const std::vector<double>> number_quantiles;
};
// A Rosin-Rammler with its number table where mass_basis needs it.
RosinRammlerSize make_rosin_rammler(double d63, double spread, double d_min, double d_max, bool mass_basis);
using SizeDistribution = std::variant<FixedSize, UniformSize, NormalSize, RosinRammlerSize>;

inline double sample_diameter(const SizeDistribution& s, Rng& r) {
  return std::visit([&](const auto& d) { return d.sample(r); }, s);
}
double sample_mass_weighted(const SizeDistribution& s, Rng& r);
inline double max_diameter(const SizeDistribution& s) {
  return std::visit([](const auto& d) { return d.max(); }, s);
}
inline double min_diameter(const SizeDistribution& s) {
  return std::visit(
      [](const auto& d) {
        if constexpr (requires { d.d_min; }) return d.d_min;
        else return d.d;
      },
      s);
}

}  // namespace turbid
