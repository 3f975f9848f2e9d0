#pragma once
// The particle models of a case's [particles] section, read and validated in one place
// (TableReader: every key has a default written back, unknown keys are errors). Keys are
// documented in docs/case-format.md; coupling/particles_setup.hpp reads the rest of the section.
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "core/config_reader.hpp"
#include "particles/dem_system.hpp"

namespace turbid {

struct DemCase {
  DemSettings settings;
  std::vector<InjectorSpec> injectors;
  double t_end = 1.0;  // default stop time of rate injectors
  // Time-step check (filled by the parser, reported in summary.json).
  double dt_rayleigh = 0, dt_hertz = 0, dt_recommended = 0, impact_velocity = 0;
  double d_min = 0, d_max = 0;  // smallest and largest simulated diameter of the injectors [m]
};

// The model keys of [particles]: integrator, skin, impact_velocity, materials, wall_material,
// contact, walls, injection; throws ConfigError naming the key, the value and what is allowed.
// The box, its faces and gravity must be in c.settings already (injection regions are checked
// against the box). Injection mode "inflow" takes its region from a face's inflow patch, which
// coupling/particles_setup fills in before.
void read_dem_models(TableReader& d, DemCase& c);

// The DEM step: the Rayleigh time of the smallest particle and the Hertz contact time of two of
// the smallest particles meeting at impact_velocity (time_step.hpp) give the recommended step,
// taken when settings.dt is 0; a larger one is a warning, one far above it an error naming
// dt_key.
void dem_time_step(DemCase& c, const std::string& dt_key);

}  // namespace turbid
