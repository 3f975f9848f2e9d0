#pragma once
// Sediment diagnostics of a channel run (seed-paper Part 1, Fig. 3-7), gathered on every rank:
//   - suspended load per unit width (paper eq. 9), Q_s,k(x) = (1/Lz) int int c_k u dy dz [m2/s],
//     per class and summed over the classes;
//   - Ellison & Turner (1959) depth averages of the current: U h = int u dy, U^2 h = int u^2 dy,
//     U C h = int u c dy, so U = (U^2 h)/(U h), h = (U h)^2/(U^2 h), C = (U C h)/(U h), with the
//     span-averaged u and the total concentration c = sum_k c_k, integrated from the bed up to the
//     first cell where u <= 0 or c falls below c_edge (the top of the current; Parker et al. 1986
//     integrate "to where u vanishes"; the c_edge test stops the integral in clear ambient water
//     that drifts downstream above the current);
//   - span-averaged profiles u(y), c(y) at chosen stations;
//   - deposit maps: mass per bed area [kg/m2] of every settling class on the (x, z) bed cells;
//   - side view: span-averaged total concentration on the (x, y) cells.
// write_sediment_sample writes them as CSV files into RUN/samples/ (rank 0).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "solver/simulation.hpp"

namespace turbid {

struct ChannelProfiles {
  std::vector<std::vector<double>> suspended_load;  // [scalar][x column]
  std::vector<double> suspended_load_total;
  std::vector<double> uh, u2h, uch;  // Ellison-Turner integrals per x column
  std::vector<double> U, h, C;       // depth-averaged velocity, thickness, concentration (NaN: no current)
};

ChannelProfiles channel_profiles(const Simulation& sim, double c_edge);

// Span-averaged cell-centre u and total concentration on the (x, y) cells, row-major y (global).
void span_averaged_fields(const Simulation& sim, std::vector<double>& u, std::vector<double>& c_total);

// Deposit of scalar s as mass per bed area [kg/m2] on the global (x, z) bed cells, index i + nx k.
std::vector<double> deposit_map(const Simulation& sim, int s);

// Total deposit volume of scalar s on the bed [m3] (global): the integral of its deposit map.
double deposit_inventory(const Simulation& sim, int s);

// The global volume budget of one scalar over a run [m3]: what summary.json reports.
struct SedimentBudget {
  double initial, inflow, outflow, deposited, eroded, bed, suspended;
  // sediment_budget_relative_error: the worse of the boundary-flux closure (in + eroded =
  // suspended + deposited + out) and the bed closure (the deposit maps hold deposited - eroded),
  // relative to initial + inflow.
  double relative_error() const {
    const double scale = std::max(initial + inflow, 1e-300);
    return std::max(std::abs(initial + inflow + eroded - outflow - deposited - suspended),
                    std::abs(initial + inflow - outflow - bed - suspended)) /
           scale;
  }
};

// A CSV of maps on the global (x, z) bed cells (index i + nx k): after the header line `head`,
// columns x, z, one per map, and their sum.
std::string bed_map_csv(const Grid& g, const std::string& head, const std::vector<std::string>& names,
                        const std::vector<std::vector<double>>& maps, const std::string& total);

// Writes RUN/samples/{channel,profiles,deposit,side}_<tag>.csv. Collective.
void write_sediment_sample(const Simulation& sim, const std::string& run_dir, const std::string& tag, double c_edge);

}  // namespace turbid
