#include "diagnostics/sediment_diagnostics.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "io/run_dir.hpp"

namespace turbid {

void span_averaged_fields(const Simulation& sim, std::vector<double>& u, std::vector<double>& c_total) {
  const Grid& g = sim.grid;
  const Decomp& d = sim.decomp;
  const std::size_t n = std::size_t(g.nx) * g.ny;
  std::vector<double> local(2 * n, 0.0), global(2 * n, 0.0);
  for (int k = 0; k < d.nzl; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < d.nxl; ++i) {
        const std::size_t q = std::size_t(j) * g.nx + d.i0 + i;
        local[q] += 0.5 * (sim.st.u(i - 1, j, k) + sim.st.u(i, j, k)) / g.nz;
        double ct = 0.0;
        for (const Field& c : sim.st.c) ct += c(i, j, k);
        local[n + q] += ct / g.nz;
      }
  MPI_Allreduce(local.data(), global.data(), int(2 * n), MPI_DOUBLE, MPI_SUM, d.comm);
  u.assign(global.begin(), global.begin() + std::ptrdiff_t(n));
  c_total.assign(global.begin() + std::ptrdiff_t(n), global.end());
}

ChannelProfiles channel_profiles(const Simulation& sim, double c_edge) {
  const Grid& g = sim.grid;
  const Decomp& d = sim.decomp;
  const std::size_t ns = sim.st.c.size(), nx = std::size_t(g.nx);
  ChannelProfiles p;
  // Q_s per class: (1/Lz) int int c u dy dz, from the product at each cell.
  std::vector<double> local(ns * nx, 0.0), global(ns * nx, 0.0);
  for (std::size_t s = 0; s < ns; ++s) {
    const Field& c = sim.st.c[s];
    for (int k = 0; k < d.nzl; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < d.nxl; ++i)
          local[s * nx + d.i0 + i] += c(i, j, k) * 0.5 * (sim.st.u(i - 1, j, k) + sim.st.u(i, j, k)) * g.dyf[j] / g.nz;
  }
  MPI_Allreduce(local.data(), global.data(), int(local.size()), MPI_DOUBLE, MPI_SUM, d.comm);
  p.suspended_load.assign(ns, std::vector<double>(nx, 0.0));
  p.suspended_load_total.assign(nx, 0.0);
  for (std::size_t s = 0; s < ns; ++s)
    for (std::size_t i = 0; i < nx; ++i) {
      p.suspended_load[s][i] = global[s * nx + i];
      p.suspended_load_total[i] += global[s * nx + i];
    }
  std::vector<double> ub, cb;
  span_averaged_fields(sim, ub, cb);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  p.uh.assign(nx, 0.0);
  p.u2h.assign(nx, 0.0);
  p.uch.assign(nx, 0.0);
  p.U.assign(nx, nan);
  p.h.assign(nx, nan);
  p.C.assign(nx, nan);
  for (std::size_t i = 0; i < nx; ++i) {
    for (int j = 0; j < g.ny; ++j) {
      const double uu = ub[std::size_t(j) * nx + i], cc = cb[std::size_t(j) * nx + i];
      if (!(uu > 0.0) || cc < c_edge) break;
      p.uh[i] += uu * g.dyf[j];
      p.u2h[i] += uu * uu * g.dyf[j];
      p.uch[i] += uu * cc * g.dyf[j];
    }
    if (p.uh[i] > 0.0 && p.u2h[i] > 0.0) {
      p.U[i] = p.u2h[i] / p.uh[i];
      p.h[i] = p.uh[i] * p.uh[i] / p.u2h[i];
      p.C[i] = p.uch[i] / p.uh[i];
    }
  }
  return p;
}

std::vector<double> deposit_map(const Simulation& sim, int s) {
  const Grid& g = sim.grid;
  const Decomp& d = sim.decomp;
  std::vector<double> local(std::size_t(g.nx) * g.nz, 0.0), global(local.size(), 0.0);
  const std::vector<double>& dep = sim.st.deposit[s];
  const double rho_p = sim.cfg.scalars[s].grain_density;
  if (!dep.empty())
    for (int k = 0; k < d.nzl; ++k)
      for (int i = 0; i < d.nxl; ++i)
        local[std::size_t(d.i0 + i) + std::size_t(g.nx) * (d.k0 + k)] = rho_p * dep[std::size_t(i) + std::size_t(d.nxl) * k];
  MPI_Allreduce(local.data(), global.data(), int(local.size()), MPI_DOUBLE, MPI_SUM, d.comm);
  return global;
}

double deposit_inventory(const Simulation& sim, int s) {
  double m = 0.0;
  for (double v : sim.st.deposit[s]) m += v;
  return global_sum(sim.decomp, m * sim.grid.dx * sim.grid.dz);
}

std::string bed_map_csv(const Grid& g, const std::string& head, const std::vector<std::string>& names,
                        const std::vector<std::vector<double>>& maps, const std::string& total) {
  std::ostringstream o;
  o.precision(9);
  o << head << "x,z";
  for (const std::string& n : names) o << "," << n;
  o << "," << total << "\n";
  const std::size_t nx = std::size_t(g.nx);
  for (int k = 0; k < g.nz; ++k)
    for (std::size_t i = 0; i < nx; ++i) {
      o << g.x_centre(int(i)) << "," << g.z_centre(k);
      double tot = 0.0;
      for (const std::vector<double>& m : maps) {
        const double v = m[i + nx * std::size_t(k)];
        o << "," << v;
        tot += v;
      }
      o << "," << tot << "\n";
    }
  return o.str();
}

void write_sediment_sample(const Simulation& sim, const std::string& run_dir, const std::string& tag, double c_edge) {
  const Grid& g = sim.grid;
  const Config& cfg = sim.cfg;
  const std::size_t ns = cfg.scalars.size(), nx = std::size_t(g.nx);
  const ChannelProfiles p = channel_profiles(sim, c_edge);
  std::vector<double> ub, cb;
  span_averaged_fields(sim, ub, cb);
  std::vector<std::vector<double>> maps(ns);
  for (std::size_t s = 0; s < ns; ++s)
    if (!sim.st.deposit[s].empty()) maps[s] = deposit_map(sim, int(s));
  // Per-class span-averaged profiles at the stations.
  std::vector<std::vector<double>> cls_prof;
  {
    const Decomp& d = sim.decomp;
    const std::size_t nst = cfg.profile_stations.size();
    std::vector<double> local(nst * ns * g.ny, 0.0), global(local.size(), 0.0);
    for (std::size_t q = 0; q < nst; ++q) {
      const int gi = std::min(int(cfg.profile_stations[q] / g.dx), g.nx - 1), i = gi - d.i0;
      if (i < 0 || i >= d.nxl) continue;
      for (std::size_t s = 0; s < ns; ++s)
        for (int k = 0; k < d.nzl; ++k)
          for (int j = 0; j < g.ny; ++j) local[(q * ns + s) * g.ny + j] += sim.st.c[s](i, j, k) / g.nz;
    }
    MPI_Allreduce(local.data(), global.data(), int(local.size()), MPI_DOUBLE, MPI_SUM, d.comm);
    cls_prof.assign(nst * ns, std::vector<double>(g.ny));
    for (std::size_t q = 0; q < nst * ns; ++q)
      for (int j = 0; j < g.ny; ++j) cls_prof[q][j] = global[q * g.ny + j];
  }
  if (sim.decomp.rank != 0) return;
  const std::string dir = run_dir + "/samples";
  std::filesystem::create_directories(dir);
  char head[160];
  std::snprintf(head, sizeof head, "# t = %.6g s, tag %s\n", sim.st.time, tag.c_str());
  {
    std::ostringstream o;
    o.precision(9);
    o << head << "x";
    for (std::size_t s = 0; s < ns; ++s) o << ",qs_" << cfg.scalars[s].name;
    o << ",qs_total,uh,u2h,uch,U,h,C\n";
    for (std::size_t i = 0; i < nx; ++i) {
      o << g.x_centre(int(i));
      for (std::size_t s = 0; s < ns; ++s) o << "," << p.suspended_load[s][i];
      o << "," << p.suspended_load_total[i] << "," << p.uh[i] << "," << p.u2h[i] << "," << p.uch[i] << "," << p.U[i]
        << "," << p.h[i] << "," << p.C[i] << "\n";
    }
    write_file_atomic(dir + "/channel_" + tag + ".csv", o.str());
  }
  {
    // profiles: y, then for each station u and c_total, then c per class
    std::ostringstream o;
    o.precision(9);
    o << head << "y";
    for (double xs : cfg.profile_stations) {
      o << ",u@" << xs << ",c@" << xs;
      for (std::size_t s = 0; s < ns; ++s) o << "," << cfg.scalars[s].name << "@" << xs;
    }
    o << "\n";
    for (int j = 0; j < g.ny; ++j) {
      o << g.yc[j];
      for (std::size_t q = 0; q < cfg.profile_stations.size(); ++q) {
        const std::size_t i = std::size_t(std::min(int(cfg.profile_stations[q] / g.dx), g.nx - 1));
        o << "," << ub[std::size_t(j) * nx + i] << "," << cb[std::size_t(j) * nx + i];
        for (std::size_t s = 0; s < ns; ++s) o << "," << cls_prof[q * ns + s][j];
      }
      o << "\n";
    }
    write_file_atomic(dir + "/profiles_" + tag + ".csv", o.str());
  }
  {
    std::vector<std::string> names;
    std::vector<std::vector<double>> filled;
    for (std::size_t s = 0; s < ns; ++s)
      if (!maps[s].empty()) {
        names.push_back("deposit_" + cfg.scalars[s].name);
        filled.push_back(std::move(maps[s]));
      }
    write_file_atomic(dir + "/deposit_" + tag + ".csv", bed_map_csv(g, head, names, filled, "deposit_total"));
  }
  {
    std::ostringstream o;
    o.precision(6);
    o << "# span-averaged total concentration at t = " << sim.st.time
      << " s; x_centres, y_centres on the first two rows, then rows of y cells (bottom first)\n";
    for (std::size_t i = 0; i < nx; ++i) o << (i ? "," : "") << g.x_centre(int(i));
    o << "\n";
    for (int j = 0; j < g.ny; ++j) o << (j ? "," : "") << g.yc[j];
    o << "\n";
    for (int j = 0; j < g.ny; ++j) {
      for (std::size_t i = 0; i < nx; ++i) o << (i ? "," : "") << cb[std::size_t(j) * nx + i];
      o << "\n";
    }
    write_file_atomic(dir + "/side_" + tag + ".csv", o.str());
  }
}

}  // namespace turbid
