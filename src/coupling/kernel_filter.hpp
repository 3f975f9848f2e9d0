#pragma once
// The smoothing kernel of the particle-to-grid transfer (particles.kernel_width; docs/dem.md).
// The particles' reaction force and volume are first deposited with the trilinear weights (the
// adjoint of the interpolation: each particle on the 8 nodes around it, a tent of one cell, full
// width at half maximum one cell), then smoothed by a diffusion filter: along each axis in turn,
// n explicit steps of the discrete diffusion equation in conservative form on the field's nodes,
//   f_a <- f_a + (F_{a+1/2} - F_{a-1/2}) / V_a,   F_{a+1/2} = D dt (f_{a+1} - f_a) / h_{a+1/2},
// V_a the node's length along the axis, h_{a+1/2} the distance between the nodes. Every link's
// flux enters its two nodes with opposite signs, so sum V f (the total force, the total particle
// volume) is conserved to round-off; no flux crosses a wall or an open face (nodes on a boundary
// face neither hold nor take anything), the flux across a periodic face wraps, and the values
// across a rank face come from a halo exchange before each step in x and z (y is rank-local).
// This is the kernel of volume-filtered Euler-Lagrange codes (Capecelatro & Desjardins 2013,
// J. Comput. Phys. 238:1, whose width is the full width at half maximum of a Gaussian): the
// filter is a Gaussian of variance sigma^2 = 2 D dt n per axis, here
//   sigma = W / (2 sqrt(2 ln 2)),   W = particles.kernel_width (m), the Gaussian's FWHM.
// On a uniform axis each step widens the kernel by exactly 2 D dt; the steps are as few as keep
// every node's weights positive with a margin of two (D dt <= V h / 4 on a uniform axis, the
// binomial 1/4, 1/2, 1/4), n = ceil(sigma^2 / (2 D dt_max)). On the stretched y axis the
// variance a step adds is 2 D dt times a node's (y_{a+1} - y_{a-1}) / (2 V_a): exact on the v
// nodes, within the grid's second differences on the cell centres.
// The composite kernel (tent, then Gaussian) has the variance h^2 / 6 + sigma^2 per axis.
#include <array>

#include "core/field.hpp"
#include "core/grid.hpp"
#include "parallel/decomp.hpp"

namespace turbid {

// Where a field's nodes sit: cell centres (eps_p, p) or the faces normal to one axis (u, v, w).
enum class NodeLayout { centres, x_faces, y_faces, z_faces };

// The filter's variance per axis (m^2) for a kernel width W (m): W^2 / (8 ln 2); 0 for W = 0.
double kernel_filter_variance(double width);

// The explicit steps the filter takes along x, y, z for `variance` on nodes `at` of grid g.
std::array<int, 3> kernel_filter_steps(const Grid& g, NodeLayout at, double variance);

// Smooths f (an intensive quantity: per unit volume, on the owned nodes of layout `at`; ghosts
// are overwritten) by the diffusion filter of `variance` (m^2 per axis). scratch: a work field of
// f's shape (sized on first use). Collective over the Decomp's ranks.
void kernel_filter(const Grid& g, const Decomp& d, NodeLayout at, double variance, Field& f, Field& scratch);

}  // namespace turbid
