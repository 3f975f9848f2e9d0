#pragma once
// Pressure projection (Chorin 1968): solve L phi = div(u*), then u = u* - grad(phi), with L the
// staggered div(grad) of the FFT solver, so the projected field is divergence-free to round-off.
// Boundary faces keep their prescribed normal velocity (Neumann for phi), except Dirichlet outflow
// faces (phi = 0 on the face), whose velocity is corrected like an interior face.
#include "core/field.hpp"
#include "core/grid.hpp"
#include "flow/boundary.hpp"
#include "flow/operators.hpp"
#include "flow/poisson_fft.hpp"

namespace turbid {

PoissonBoundaries poisson_boundaries(const Config& c);

// The fluid fraction eps of the volume-filtered equations (coupling/particles_setup.hpp) at the
// velocity nodes (face values, 1 on the domain's boundary faces; ghosts valid), and its rate of
// change d eps / dt at the cell centres.
struct FluidFraction {
  Field u, v, w, rate;
};

// Divergence of the face velocities at the local cell centres (ghosts of u, v, w valid).
void divergence(const Grid& g, const Extents& e, const Field& u, const Field& v, const Field& w, Field& div);

// Projects (u, v, w) in place; phi receives the potential (ghosts filled). Returns nothing; the
// ghosts of u, v, w are stale afterwards.
// With a fluid fraction (volume-filtered equations) it projects the superficial velocity eps u
// with the same constant-coefficient solver: L phi = div(eps u*) + d eps/dt, eps u = eps u* -
// grad(phi), so that div(eps u) = -d eps/dt to round-off (the kinematic pressure force is then
// grad(phi) / eps per unit dt; docs/dem.md says where that differs from grad p).
void project(PoissonSolver& solver, const Grid& g, const Decomp& d, const Extents& e, const Boundaries& b,
             Field& u, Field& v, Field& w, Field& phi, const FluidFraction* eps = nullptr);

}  // namespace turbid
