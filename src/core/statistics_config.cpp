#include "core/statistics_config.hpp"

#include <cstdio>
#include <string>

#include "core/config.hpp"
#include "core/config_reader.hpp"

namespace turbid {

void parse_statistics(TableReader& root, Config& c) {
  if (!root.has("statistics")) return;
  if (!c.solve_fluid)
    throw ConfigError("key 'statistics': the statistics are the water's; a particle-only case (fluid.solve = false) has "
                      "none (remove the section)");
  TableReader s = root.table("statistics");
  StatisticsConfig& st = c.statistics;
  st.enabled = true;
  // A window that opens at or after time.end would hold no sample at all.
  st.start = s.real("start", 0.0, Range{0.0, c.t_end, false, true});
  st.interval = s.real("interval", 0.0, Range::nonnegative());
  if (st.interval > 0 && (c.t_end - st.start) / st.interval > 1e8) {
    char b[160];
    std::snprintf(b, sizeof b, "%g s would make %.3g samples between start = %g s and time.end = %g s; at most 1e8 "
                  "(0 samples every step)", st.interval, (c.t_end - st.start) / st.interval, st.start, c.t_end);
    s.fail("interval", b);
  }
  // Profiles along y at x stations: the diagnostics' stations unless given here. Where x is
  // periodic the profile is averaged over x instead, and stations are not read.
  if (!c.periodic(0)) {
    if (s.has("stations")) st.stations = s.reals("stations", {}, 0, Range::closed(0.0, c.lx));
    else st.stations = c.profile_stations;
  } else if (s.has("stations")) {
    s.fail("stations", "x is periodic: the profile is averaged over x (statistics/profiles_*.csv); remove the stations");
  }
  st.fields = s.boolean("fields", true);
  s.finish();
}

}  // namespace turbid
