#pragma once
// Particle size distributions (diameters, m), sampled by inverse transform from a seeded
// generator so that every rank draws the same sequence.
//   fixed          d
//   uniform        d ~ U(d_min, d_max)
//   normal         d ~ N(mean, std) truncated to [d_min, d_max] (rejection)
//   rosin_rammler  F(d) = 1 - exp(-(d / d_63)^n) (Rosin & Rammler 1933), truncated to
//                  [d_min, d_max] by drawing F uniformly in [F(d_min), F(d_max)]; the paper's
//                  coarse fraction is 12-200 um.
#include <array>
#include <cmath>
#include <cstdint>
#include <variant>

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
  double sample(Rng& r) const;
  double max() const { return d_max; }
  double cdf(double d) const { return 1 - std::exp(-std::pow(d / d63, spread)); }
};
using SizeDistribution = std::variant<FixedSize, UniformSize, NormalSize, RosinRammlerSize>;

inline double sample_diameter(const SizeDistribution& s, Rng& r) {
  return std::visit([&](const auto& d) { return d.sample(r); }, s);
}
inline double max_diameter(const SizeDistribution& s) {
  return std::visit([](const auto& d) { return d.max(); }, s);
}

}  // namespace turbid
