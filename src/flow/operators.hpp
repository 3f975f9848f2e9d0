#pragma once
// Loop extents shared by the flow kernels: which staggered unknowns a rank updates. Boundary faces
// of non-periodic directions are set by the boundary conditions, not by the momentum equation.
#include <array>
#include <cmath>

#include "core/config.hpp"
#include "core/grid.hpp"
#include "parallel/decomp.hpp"

namespace turbid {

struct Extents {
  int nx = 0, ny = 0, nz = 0;  // local cell counts
  int u_end = 0;               // u updated for i in [0, u_end)
  int v_end = 0;               // v updated for j in [0, v_end)
  int w_end = 0;               // w updated for k in [0, w_end)
  bool two_d = false;          // one cell across z with periodic z: w stays zero
};

inline Extents make_extents(const Config& c, const Grid& g, const Decomp& d) {
  Extents e;
  e.nx = d.nxl;
  e.ny = g.ny;
  e.nz = d.nzl;
  e.u_end = (d.owns_east_boundary() && !c.periodic(0)) ? d.nxl - 1 : d.nxl;
  e.v_end = g.ny - 1;
  e.w_end = (d.owns_north_boundary() && !c.periodic(2)) ? d.nzl - 1 : d.nzl;
  e.two_d = g.nz == 1;
  return e;
}

// Gravity vector in the bed-aligned frame: g_x = g sin(theta), g_y = -g cos(theta); along -x
// when domain.vertical = "x".
inline std::array<double, 3> gravity_vector(const Config& c) {
  if (c.vertical == "x") return {-c.gravity, 0.0, 0.0};
  const double theta = std::atan(c.slope);
  return {c.gravity * std::sin(theta), -c.gravity * std::cos(theta), 0.0};
}

}  // namespace turbid
