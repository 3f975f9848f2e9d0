#pragma once
// Time statistics of a run ([statistics], docs/case-format.md): from statistics.start on, one
// sample every statistics.interval seconds (0: every step) of the water's velocity u, v, w
// (interpolated to the cell centres), pressure, nu_t and every scalar, and with [particles] the
// particles' volume fraction and volume flux eps_p u_p (spread onto the cells as the coupling
// spreads their volume, coupling/fluid_forces.hpp), on every cell of the grid:
//   - means of every quantity and the central second moments <u'u'>, <v'v'>, <w'w'>, <u'v'>,
//     <u'w'>, <v'w'> by Welford's (1962) running update, which keeps the fluctuations' round-off
//     independent of the mean (no <uu> - <u><u> cancellation);
//   - profiles along y: the cells of a station's x column (or of every column where x is
//     periodic), over z where z is periodic (or the grid is 2-D), else the cells at mid-span,
//     pooled by Chan, Golub & LeVeque's (1979) combination of equal-size samples:
//     mean = (1/m) sum_i mean_i, C = sum_i C_i + n sum_i (a_i - a)(b_i - b);
//     the mean particle velocity is the mean volume flux over the mean volume fraction.
// Every sample has the same weight. The state goes into the checkpoint (statistics_NNNN.bin per
// rank), so that a continued run accumulates what an uninterrupted one does.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/field.hpp"
#include "core/statistics_config.hpp"

namespace turbid {

struct Simulation;

// Per-point running means and central co-moments of a set of quantities (Welford 1962). Call
// begin_sample() once per sample, then add() once per point.
struct RunningMoments {
  std::size_t points = 0, quantities = 0;
  std::vector<std::array<int, 2>> pairs;  // the co-moments kept, as quantity indices
  long samples = 0;
  std::vector<double> mean;      // [point * quantities + q]
  std::vector<double> comoment;  // [point * pairs.size() + p]: sum over samples of (x_a - mean_a)(x_b - mean_b)
  std::vector<double> delta;     // scratch of add()

  RunningMoments() = default;
  RunningMoments(std::size_t n_points, std::size_t n_quantities, std::vector<std::array<int, 2>> kept);
  void begin_sample() { ++samples; }
  // The sample's values x[0..quantities) at one point.
  void add(std::size_t point, const double* x);
  // The covariance (population, 1/n) of pair p at a point.
  double covariance(std::size_t point, std::size_t p) const {
    return samples > 0 ? comoment[point * pairs.size() + p] / double(samples) : 0.0;
  }
};

struct FlowStatistics {
  StatisticsConfig cfg;
  std::vector<std::string> names;  // the quantities, in the order of RunningMoments
  int n_scalars = 0;
  bool particles = false;
  RunningMoments moments;  // points: this rank's cells, i + nxl (j + ny k)
  double next_sample = 0.0;
  double first_time = -1.0, last_time = -1.0;  // of the samples taken (-1: none yet)
  std::array<Field, 4> particle_work;  // particle volume fraction and volume flux per cell
};

std::unique_ptr<FlowStatistics> make_statistics(const Simulation& sim);

// Takes a sample if one is due at the current time (collective; every rank decides alike).
void sample_statistics(Simulation& sim, double eps_t);

// RUN/statistics/profiles_<tag>.csv and, with statistics.fields, fields_<tag>.pvtr (ParaView).
// Collective.
void write_statistics(const Simulation& sim, const std::string& run_dir, const std::string& tag);

// The summary.json entry: window, interval and number of samples.
std::string statistics_summary_json(const FlowStatistics& s);

// Checkpoint: each rank writes its block (dir/statistics_NNNN.bin); a restart on any process
// grid takes the cells of its block from the files that hold them. A checkpoint without
// statistics leaves them empty (statistics added on a restart start there).
void write_statistics_state(const Simulation& sim, const std::string& checkpoint_dir);
void read_statistics_state(Simulation& sim, const std::string& checkpoint_dir);

}  // namespace turbid
