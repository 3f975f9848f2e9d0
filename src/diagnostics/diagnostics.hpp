#pragma once
// Run diagnostics: front position, kinetic energy, scalar inventory and budget, health check.
#include <array>
#include <string>
#include <vector>

#include "solver/simulation.hpp"

namespace turbid {

// Depth- and span-averaged scalar s per global x column: (1 / (H Lz)) int int c dy dz (global).
std::vector<double> depth_averaged_profile(const Simulation& sim, int s);

// Position of the front: the furthest column downstream (largest x beyond `origin`) whose depth
// average exceeds `level`, linearly interpolated to the crossing. Returns origin when none.
double front_position(const std::vector<double>& profile, double dx, double level, double origin);

// Domain-averaged kinetic energy per unit mass, 0.5 <u.u> [m2/s2] (global).
double kinetic_energy(const Simulation& sim);

// Integral of scalar s over the domain [m3 of scalar] (global).
double scalar_inventory(const Simulation& sim, int s);

// Span-averaged scalar s on the (x, y) cells, gathered on every rank (side view), row-major y.
std::vector<double> side_view(const Simulation& sim, int s);

// Front speed by least squares over the samples whose position lies in [x_lo, x_hi]; NaN when
// fewer than 3 samples qualify.
double fit_front_speed(const std::vector<double>& t, const std::vector<double>& x, double x_lo, double x_hi);

struct Health {
  bool ok = true;
  double max_speed = 0.0;
  std::array<double, 3> where{0, 0, 0};  // position of the largest speed (or of the first NaN)
};
// Looks for NaN and runaway velocities (speed above limit). Collective.
Health health_check(const Simulation& sim, double speed_limit);

}  // namespace turbid
