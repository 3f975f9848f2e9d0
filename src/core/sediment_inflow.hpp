#pragma once
// [sediment_inflow]: one grain-size distribution for an inflow patch, split at a cut diameter into
// Eulerian classes (below d_cut) and a Lagrangian injector (above it), so that the inflow's mass
// flux of every size matches the distribution (docs/case-format.md, "Sediment inflow").
//
// expand_sediment_inflow rewrites the case document before it is parsed: it appends the
// [[scalars]] classes, the patch's excess_density entries and the [[particles.injection]]
// entries, and records their names in the table (generated_classes, generated_injectors, ...):
// a resolved configuration (turbid check, config.resolved.toml, a checkpoint's case.toml) is
// expanded again from the table as it then is, the earlier entries removed first (a --set of a
// sediment_inflow key on a restart takes effect).
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "particles/size_distribution.hpp"

namespace turbid {

// int_a^b d^k f(d) dd for the Rosin-Rammler NUMBER density f = dF/dd, F = 1 - exp(-(d/d63)^n)
// (not truncated, not normalised); k = 3 gives mass, k = 5 with k = 3 the Stokes-equivalent
// diameter. Composite Gauss-Legendre in ln d (relative error ~1e-15).
double rosin_rammler_moment(double d63, double spread, int k, double a, double b);

// int_a^b d^k dm over the mass measure of s: the number density's moment k of a number basis,
// the moment k - 3 of a mass basis (dm = dF).
double rosin_rammler_mass_moment(const RosinRammlerSize& s, int k, double a, double b);

// The mass fraction of [a, b] in the distribution truncated to [d_min, d_max].
double rosin_rammler_mass_fraction(const RosinRammlerSize& s, double a, double b);

// Expands doc's [sediment_inflow] (nothing without one); returns warnings (a d_cut outside the
// distribution's range). Throws ConfigError naming the key on bad input.
std::vector<std::string> expand_sediment_inflow(toml::table& doc);

}  // namespace turbid
