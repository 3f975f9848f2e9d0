#include "coupling/kernel_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace turbid {

namespace {

// One axis of a node layout: the active nodes [0, last] (global indices), periodic or not, and
// along y the node lengths V_a and link lengths h_{a+1/2} (uniform axes: the spacing).
struct Axis {
  int last = 0;
  bool periodic = false;
  double spacing = 0;           // uniform axes
  std::vector<double> vol, gap;  // y: V_a (a = 0..last) and h between a and a + 1 (a = 0..last-1)
};

Axis axis_of(const Grid& g, NodeLayout at, int axis, bool periodic) {
  Axis a;
  a.periodic = periodic;
  const NodeLayout faces = axis == 0 ? NodeLayout::x_faces : axis == 1 ? NodeLayout::y_faces : NodeLayout::z_faces;
  const int n = axis == 0 ? g.nx : axis == 1 ? g.ny : g.nz;
  // Nodes on faces: the last face is the boundary's, unless the axis is periodic (then face n - 1
  // is the image of face -1 and carries its own value).
  a.last = at == faces && !periodic ? n - 2 : n - 1;
  if (axis != 1) {
    a.spacing = axis == 0 ? g.dx : g.dz;
    return a;
  }
  for (int j = 0; j <= a.last; ++j) a.vol.push_back(at == faces ? g.dyc[j] : g.dyf[j]);
  for (int j = 0; j < a.last; ++j) a.gap.push_back(at == faces ? g.dyf[j + 1] : g.dyc[j]);
  return a;
}

// The largest D dt with positive weights (margin two) on the axis.
double largest_step(const Axis& a) {
  if (a.vol.empty()) return 0.25 * a.spacing * a.spacing;
  double best = std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < a.vol.size(); ++j) {
    double links = 0;
    if (j > 0) links += 1.0 / a.gap[j - 1];
    if (j + 1 < a.vol.size()) links += 1.0 / a.gap[j];
    if (links > 0) best = std::min(best, 0.5 * a.vol[j] / links);
  }
  return best;
}

bool has_axis(const Grid& g, int axis) { return axis != 2 || g.nz > 1; }

// n steps of D dt = ddt along x or z (uniform, split over ranks; halo exchange before each).
void filter_uniform(const Decomp& d, int axis, const Axis& a, double ddt, int n, Field& f, Field& tmp) {
  const double nu = ddt / (a.spacing * a.spacing);
  const int first = axis == 0 ? d.i0 : d.k0;
  // A link from global node c to c + 1 carries flux when both are active (or the axis wraps).
  auto link = [&](int c) { return a.periodic || (c >= 0 && c + 1 <= a.last); };
  for (int step = 0; step < n; ++step) {
    if (axis == 0) exchange_halo_x(d, f);
    else exchange_halo_z(d, f);
    tmp = f;
    for (int k = 0; k < d.nzl; ++k)
      for (int j = 0; j < f.ny; ++j)
        for (int i = 0; i < d.nxl; ++i) {
          const int q = axis == 0 ? i : k, c = first + q;
          if (!a.periodic && c > a.last) continue;  // the boundary face: holds nothing
          const double here = tmp(i, j, k);
          const double hi = axis == 0 ? tmp(i + 1, j, k) : tmp(i, j, k + 1);
          const double lo = axis == 0 ? tmp(i - 1, j, k) : tmp(i, j, k - 1);
          const double flux_hi = link(c) ? nu * (hi - here) : 0.0;
          const double flux_lo = link(c - 1) ? nu * (here - lo) : 0.0;
          f(i, j, k) = here + (flux_hi - flux_lo);
        }
  }
}

// n steps along y (stretched, whole columns on every rank).
void filter_y(const Decomp& d, const Axis& a, double ddt, int n, Field& f) {
  const int m = a.last + 1;
  std::vector<double> col(static_cast<size_t>(m)), flux(static_cast<size_t>(std::max(m - 1, 0)));
  for (int k = 0; k < d.nzl; ++k)
    for (int i = 0; i < d.nxl; ++i) {
      for (int j = 0; j < m; ++j) col[size_t(j)] = f(i, j, k);
      for (int step = 0; step < n; ++step) {
        for (int j = 0; j + 1 < m; ++j) flux[size_t(j)] = ddt * (col[size_t(j + 1)] - col[size_t(j)]) / a.gap[size_t(j)];
        for (int j = 0; j < m; ++j) {
          const double in = (j + 1 < m ? flux[size_t(j)] : 0.0) - (j > 0 ? flux[size_t(j - 1)] : 0.0);
          col[size_t(j)] += in / a.vol[size_t(j)];
        }
      }
      for (int j = 0; j < m; ++j) f(i, j, k) = col[size_t(j)];
    }
}

}  // namespace

double kernel_filter_variance(double width) { return width * width / (8.0 * std::log(2.0)); }

std::array<int, 3> kernel_filter_steps(const Grid& g, NodeLayout at, double variance) {
  std::array<int, 3> n{0, 0, 0};
  if (variance <= 0) return n;
  for (int axis = 0; axis < 3; ++axis) {
    if (!has_axis(g, axis)) continue;
    const Axis a = axis_of(g, at, axis, false);
    if (a.last < 1) continue;  // one node: nothing to spread to
    n[size_t(axis)] = static_cast<int>(std::ceil(variance / (2.0 * largest_step(a)) - 1e-12));
  }
  return n;
}

void kernel_filter(const Grid& g, const Decomp& d, NodeLayout at, double variance, Field& f, Field& scratch) {
  if (variance <= 0) return;
  const std::array<int, 3> n = kernel_filter_steps(g, at, variance);
  for (int axis = 0; axis < 3; ++axis) {
    const int steps = n[size_t(axis)];
    if (steps == 0) continue;
    const Axis a = axis_of(g, at, axis, axis == 0 ? d.periodic_x : axis == 2 ? d.periodic_z : false);
    const double ddt = variance / (2.0 * steps);  // 2 D dt n = variance
    if (axis == 1) filter_y(d, a, ddt, steps, f);
    else filter_uniform(d, axis, a, ddt, steps, f, scratch);
  }
}

}  // namespace turbid
