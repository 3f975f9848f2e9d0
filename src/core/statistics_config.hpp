#pragma once
// The [statistics] section of a case: time statistics of the flow (and the particles) on the grid,
// accumulated from `start` on, one sample every `interval` seconds of simulated time (0: every
// step); profiles at `stations`. Read and validated by parse_statistics (statistics_config.cpp),
// accumulated and written by diagnostics/statistics.hpp. Keys: docs/case-format.md.
#include <vector>

namespace turbid {

class TableReader;
struct Config;

struct StatisticsConfig {
  bool enabled = false;           // the case has a [statistics] section
  double start = 0.0;             // [s] first sample at the first step at or after it
  double interval = 0.0;          // [s] between samples; 0: every step
  std::vector<double> stations;   // x [m] of the profiles (not used where x is periodic)
  bool fields = true;             // also write the statistics on the grid for ParaView
};

// Reads root's [statistics] (if present) into c.statistics; throws ConfigError naming the key.
// Needs c's domain, time and diagnostics already read.
void parse_statistics(TableReader& root, Config& c);

}  // namespace turbid
