#include "sediment/classes.hpp"

#include <algorithm>

#include "flow/scalar_transport.hpp"

namespace turbid {

SedimentModel make_sediment_model(const Config& c, const Field& like, int nx, int nz,
                                  std::vector<std::vector<double>>& deposit) {
  SedimentModel m;
  const std::size_t ns = c.scalars.size(), ncol = std::size_t(nx) * nz;
  deposit.assign(ns, {});
  m.deposit0.assign(ns, {});
  m.net_deposition.assign(ns, {});
  m.erosion.assign(ns, {});
  m.erosion_params.assign(ns, ErodingClass{});
  for (std::size_t s = 0; s < ns; ++s) {
    const ScalarConfig& sc = c.scalars[s];
    if (sc.solid) m.solid.push_back(int(s));
    if (sc.hindered) m.any_hindered = true;
    if (sc.settling_velocity > 0.0) {
      m.settling.push_back(int(s));
      deposit[s].assign(ncol, 0.0);
      m.deposit0[s].assign(ncol, 0.0);
      m.net_deposition[s].assign(ncol, 0.0);
    }
    if (sc.erosion) {
      m.eroding.push_back(int(s));
      m.erosion[s].assign(ncol, 0.0);
      ErodingClass& e = m.erosion_params[s];
      e.settling_velocity = sc.settling_velocity;
      e.diameter = sc.diameter;
      e.submerged_specific_gravity = sc.grain_density / c.density - 1.0;
      e.nu = c.nu;
      e.g = c.gravity;
    }
  }
  // (with a constant Sc_t the sweeps read nu_t / Sc_t from nu_t itself: solver/step.cpp)
  if (ns > 0 && c.schmidt_sgs_mode == "dynamic") m.alpha_sgs = Field(like.nx, like.ny, like.nz, like.ng);
  m.hindrance_of.assign(ns, -1);
  for (std::size_t s = 0; s < ns; ++s) {
    const ScalarConfig& sc = c.scalars[s];
    if (!(sc.hindered && sc.hindered_exponent > 0.0 && sc.settling_velocity > 0.0)) continue;
    const auto it = std::find(m.hindrance_exponent.begin(), m.hindrance_exponent.end(), sc.hindered_exponent);
    m.hindrance_of[s] = int(it - m.hindrance_exponent.begin());
    if (it == m.hindrance_exponent.end()) {
      m.hindrance_exponent.push_back(sc.hindered_exponent);
      m.hindrance.emplace_back(like.nx, like.ny, like.nz, like.ng);
    }
  }
  if (!m.eroding.empty()) m.deposit_total.assign(ncol, 0.0);
  // (a settling scalar without a diameter has no place in the size distribution: then none)
  m.all_diameters = std::all_of(m.settling.begin(), m.settling.end(), [&](int s) { return c.scalars[s].diameter > 0.0; });
  m.mixed_bed = !m.eroding.empty() && m.settling.size() > 1 && m.all_diameters;
  for (int s : m.settling) m.settling_diameter.push_back(c.scalars[s].diameter);
  m.bed_mixture_factor.assign(ns, {});
  if (ns > 1) m.mixture.assign(1, Field(like.nx, like.ny, like.nz, like.ng));
  return m;
}

BedExchange bed_exchange(SedimentModel& sed, int s) {
  BedExchange bed;
  if (sed.hindrance_of[s] >= 0) bed.hindrance = &sed.hindrance[sed.hindrance_of[s]];
  if (!sed.erosion[s].empty()) bed.erosion = sed.erosion[s].data();
  if (!sed.net_deposition[s].empty()) bed.net_deposition = sed.net_deposition[s].data();
  return bed;
}

namespace {

// Weighted sums of the classes, out_m = sum_s w_ms a_s (m < M outputs), summed in the order of
// the classes; K <= 8 classes per full-length pass (kFirst: the pass that starts the sums; more
// classes take further passes, with the same order of additions). The hardware prefetcher
// follows these long streams well (one pass over eight classes was 0.3-0.6 ms per step faster
// than two over four at 480 000 cells, which read and wrote the sums twice); blocks that hopped
// from array to array (an earlier layout) ran at a third of the memory bandwidth.
template <int K, int M, bool kFirst>
void accumulate(const double* const* a, const double* const* w, double* const* out, std::size_t n) {
  // (the weights and pointers in locals: the compiler cannot tell that the stores leave them be)
  double wl[M][K];
  const double* al[K];
  double* ol[M];
  for (int m = 0; m < M; ++m) {
    ol[m] = out[m];
    for (int s = 0; s < K; ++s) wl[m][s] = w[m][s];
  }
  for (int s = 0; s < K; ++s) al[s] = a[s];
#pragma GCC ivdep
  for (std::size_t q = 0; q < n; ++q)
    for (int m = 0; m < M; ++m) {
      double acc = kFirst ? 0.0 : ol[m][q];
      for (int s = 0; s < K; ++s) acc += wl[m][s] * al[s][q];
      ol[m][q] = acc;
    }
}

template <int M, bool kFirst>
void accumulate(int k, const double* const* a, const double* const* w, double* const* out, std::size_t n) {
  switch (k) {
    case 1: accumulate<1, M, kFirst>(a, w, out, n); break;
    case 2: accumulate<2, M, kFirst>(a, w, out, n); break;
    case 3: accumulate<3, M, kFirst>(a, w, out, n); break;
    case 4: accumulate<4, M, kFirst>(a, w, out, n); break;
    case 5: accumulate<5, M, kFirst>(a, w, out, n); break;
    case 6: accumulate<6, M, kFirst>(a, w, out, n); break;
    case 7: accumulate<7, M, kFirst>(a, w, out, n); break;
    default: accumulate<8, M, kFirst>(a, w, out, n); break;
  }
}

// out[m] = sum_s w[m][s] a_s over n points for M = 1 or 2 outputs, each class read once.
template <int M>
void weighted_sums(const std::vector<const double*>& a, const std::vector<double> (&w)[M], double* const (&out)[M],
                   std::size_t n) {
  for (std::size_t s0 = 0; s0 < a.size(); s0 += 8) {
    const int k = int(std::min<std::size_t>(8, a.size() - s0));
    const double* ws[M];
    for (int m = 0; m < M; ++m) ws[m] = w[m].data() + s0;
    if (s0 == 0) accumulate<M, true>(k, a.data(), ws, out, n);
    else accumulate<M, false>(k, a.data() + s0, ws, out, n);
  }
}

}  // namespace

void update_stage_sums(SedimentModel& sed, const std::vector<double>& excess_density_ratio, const std::vector<Field>& c,
                       bool hindrance_too) {
  const bool mix = !sed.mixture.empty(), solids = hindrance_too && !sed.hindrance.empty();
  if (!mix && !solids) return;
  const std::size_t n = c[0].a.size();
  // The mixture excess density and the total solids fraction (into the first hindrance field)
  // in one read of the classes; a class that is not solid adds 0 to the total.
  std::vector<const double*> a;
  std::vector<double> solid_weight(c.size(), 0.0);
  for (int s : sed.solid) solid_weight[s] = 1.0;
  for (std::size_t s = 0; s < c.size(); ++s)
    if (mix || solid_weight[s] > 0.0) a.push_back(c[s].a.data());
  double* total = solids ? sed.hindrance[0].a.data() : nullptr;
  if (a.empty()) {  // hindered without any solid class (not reachable from a case file): clear water
    if (solids) std::fill(total, total + n, 0.0);
  } else if (mix && solids) {
    const std::vector<double> w[2] = {excess_density_ratio, solid_weight};
    double* const out[2] = {sed.mixture[0].a.data(), total};
    weighted_sums<2>(a, w, out, n);
  } else if (mix) {
    const std::vector<double> w[1] = {excess_density_ratio};
    double* const out[1] = {sed.mixture[0].a.data()};
    weighted_sums<1>(a, w, out, n);
  } else {
    const std::vector<double> w[1] = {std::vector<double>(a.size(), 1.0)};
    double* const out[1] = {total};
    weighted_sums<1>(a, w, out, n);
  }
  if (!solids) return;
  // The Richardson-Zaki factors of each exponent from the total (the first one last, in place),
  // row by row (x lines, ghosts included). Where the total is below 2^-54, 1 - c_total rounds to
  // 1 and the factor is exactly 1: a row of such cells (clear water above and ahead of a
  // current) is filled without the power function, which gives the same values bit for bit.
  const std::size_t len = std::size_t(c[0].sy);
  for (std::size_t r0 = 0; r0 < n; r0 += len) {
    int turbid_cells = 0;  // (a count, not a bool: the loop vectorises)
    for (std::size_t q = r0; q < r0 + len; ++q) turbid_cells += !(total[q] < 0x1p-54);
    const bool clear = turbid_cells == 0;
    for (std::size_t h = sed.hindrance.size(); h-- > 0;) {
      double* out = sed.hindrance[h].a.data();
      const double n_rz = sed.hindrance_exponent[h];
      if (clear) std::fill(out + r0, out + r0 + len, 1.0);
      else
        for (std::size_t q = r0; q < r0 + len; ++q) out[q] = hindrance(total[q], n_rz);
    }
  }
}

}  // namespace turbid
