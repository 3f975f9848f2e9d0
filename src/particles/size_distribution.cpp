#include "particles/size_distribution.hpp"

#include <algorithm>
#include <numbers>

namespace turbid {

namespace {
uint64_t splitmix(uint64_t& x) {
  uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

Rng::Rng(uint64_t seed) {
  for (auto& s : s_) s = splitmix(seed);
}

uint64_t Rng::next() {
  const uint64_t r = rotl(s_[1] * 5, 7) * 9, t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return r;
}

double Rng::normal() {
  double u1 = uniform();
  while (u1 <= 0) u1 = uniform();
  const double u2 = uniform();
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

double NormalSize::sample(Rng& r) const {
  for (int k = 0; k < 10000; ++k) {
    const double d = mean + std * r.normal();
    if (d >= d_min && d <= d_max) return d;
  }
  return std::clamp(mean, d_min, d_max);
}

double RosinRammlerSize::sample_mass(Rng& r) const {
  const double f0 = cdf(d_min), f1 = cdf(d_max);
  const double f = r.uniform(f0, f1);
  return d63 * std::pow(-std::log1p(-f), 1.0 / spread);
}

double RosinRammlerSize::sample(Rng& r) const {
  if (!mass_basis) return sample_mass(r);  // the same inverse, of the number fraction
  const std::vector<double>& q = *number_quantiles;
  const double u = r.uniform() * kTable;
  const int i = std::min(int(u), kTable - 1);
  return std::exp(q[size_t(i)] + (u - i) * (q[size_t(i) + 1] - q[size_t(i)]));
}

RosinRammlerSize make_rosin_rammler(double d63, double spread, double d_min, double d_max, bool mass_basis) {
  RosinRammlerSize s{d63, spread, d_min, d_max, mass_basis, nullptr};
  if (!mass_basis) return s;
  // The cumulative number fraction on a fine grid of ln d: dN = F'(d) / d^3 dd
  // = n x e^{-x} d^{-3} d(ln d), x = (d / d63)^n, by the midpoint rule, then inverted.
  constexpr int kFine = 64 * RosinRammlerSize::kTable;
  const double la = std::log(d_min), h = (std::log(d_max) - la) / kFine;
  std::vector<double> cum(kFine + 1, 0.0);
  for (int k = 0; k < kFine; ++k) {
    const double d = std::exp(la + (k + 0.5) * h), x = std::pow(d / d63, spread);
    cum[size_t(k) + 1] = cum[size_t(k)] + spread * x * std::exp(-x) / (d * d * d) * h;
  }
  auto q = std::make_shared<std::vector<double>>(RosinRammlerSize::kTable + 1);
  (*q)[0] = la;
  (*q)[RosinRammlerSize::kTable] = std::log(d_max);
  size_t k = 0;
  for (int m = 1; m < RosinRammlerSize::kTable; ++m) {
    const double target = cum.back() * m / RosinRammlerSize::kTable;
    while (cum[k + 1] < target) ++k;
    const double t = (target - cum[k]) / (cum[k + 1] - cum[k]);
    (*q)[size_t(m)] = la + (double(k) + t) * h;
  }
  s.number_quantiles = std::move(q);
  return s;
}

double sample_mass_weighted(const SizeDistribution& s, Rng& r) {
  if (const auto* rr = std::get_if<RosinRammlerSize>(&s); rr && rr->mass_basis) return rr->sample_mass(r);
  const double d_top = max_diameter(s);
  double d = sample_diameter(s, r);
  while (r.uniform() * d_top * d_top * d_top >= d * d * d) d = sample_diameter(s, r);
  return d;
}

}  // namespace turbid
