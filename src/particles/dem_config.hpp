#pragma once
// The [dem], [time] and [output] sections of a DEM-only case, read and validated in one place
// (TableReader: every key has a default written back, unknown keys are errors). Keys are
// documented in docs/case-format-dem.md.
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "core/config_reader.hpp"
#include "particles/dem_system.hpp"

namespace turbid {

struct DemCase {
  DemSettings settings;
  std::vector<InjectorSpec> injectors;
  double t_end = 1.0;
  double snapshot_interval = 0.05;  // s of simulated time; 0: none
  double series_interval = 0.005;
  double progress_interval = 2.0;   // wall seconds between progress lines
  // Time-step check (filled by the parser, reported in summary.json).
  double dt_rayleigh = 0, dt_hertz = 0, dt_recommended = 0, impact_velocity = 0;
  double d_min = 0, d_max = 0;  // smallest and largest simulated diameter of the injectors [m]
};

// Reads and validates; throws ConfigError naming the key, the value and what is allowed.
DemCase read_dem_case(toml::table& doc);

// The keys a DEM-only [dem] table and a flow case's [particles] table share: integrator, skin,
// impact_velocity, materials, wall_material, contact, walls, injection. The box, its faces and
// gravity must be in c.settings already (injection regions are checked against the box).
// flow_case: injection mode "inflow" is allowed (coupling/particles_setup fills it in).
void read_dem_models(TableReader& d, DemCase& c, bool flow_case = false);

// The DEM step: the Rayleigh time of the smallest particle and the Hertz contact time of two of
// the smallest particles meeting at impact_velocity (time_step.hpp) give the recommended step,
// taken when settings.dt is 0; a larger one is a warning, one far above it an error naming
// dt_key.
void dem_time_step(DemCase& c, const std::string& dt_key);

}  // namespace turbid
