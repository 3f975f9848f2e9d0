#include "diagnostics/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "core/binary_io.hpp"
#include "coupling/fluid_forces.hpp"
#include "io/collective.hpp"
#include "io/run_dir.hpp"
#include "io/vtk.hpp"
#include "solver/simulation.hpp"

namespace fs = std::filesystem;

namespace turbid {

RunningMoments::RunningMoments(std::size_t n_points, std::size_t n_quantities, std::vector<std::array<int, 2>> kept)
    : points(n_points),
      quantities(n_quantities),
      pairs(std::move(kept)),
      mean(n_points * n_quantities, 0.0),
      comoment(n_points * pairs.size(), 0.0),
      delta(n_quantities, 0.0) {}

void RunningMoments::add(std::size_t point, const double* x) {
  // Welford: with d = x - mean before the update, mean += d / n and C_ab += d_a (x_b - mean_b)
  // with mean_b after it.
  const double inv_n = 1.0 / double(samples);
  double* m = &mean[point * quantities];
  for (std::size_t q = 0; q < quantities; ++q) {
    delta[q] = x[q] - m[q];
    m[q] += delta[q] * inv_n;
  }
  double* c = &comoment[point * pairs.size()];
  for (std::size_t p = 0; p < pairs.size(); ++p) c[p] += delta[std::size_t(pairs[p][0])] * (x[pairs[p][1]] - m[pairs[p][1]]);
}

namespace {

// The quantities' order: u, v, w first (the pairs refer to them), then p, nu_t, the scalars and
// the particles' volume fraction and volume flux.
constexpr int kU = 0, kV = 1, kW = 2, kP = 3, kNut = 4, kFirstScalar = 5;
const std::vector<std::array<int, 2>> kPairs{{kU, kU}, {kV, kV}, {kW, kW}, {kU, kV}, {kU, kW}, {kV, kW}};
const char* const kPairNames[] = {"u_rms", "v_rms", "w_rms", "uv", "uw", "vw"};

int first_particle_quantity(const FlowStatistics& s) { return kFirstScalar + s.n_scalars; }

}  // namespace

std::unique_ptr<FlowStatistics> make_statistics(const Simulation& sim) {
  auto s = std::make_unique<FlowStatistics>();
  s->cfg = sim.cfg.statistics;
  s->names = {"u", "v", "w", "p", "nu_t"};
  for (const ScalarConfig& sc : sim.cfg.scalars) s->names.push_back(sc.name);
  s->n_scalars = int(sim.cfg.scalars.size());
  s->particles = sim.particles != nullptr;
  if (s->particles) {
    for (const char* n : {"particle_volume_fraction", "particle_flux_x", "particle_flux_y", "particle_flux_z"})
      s->names.push_back(n);
    for (Field& f : s->particle_work) f = Field(sim.decomp.nxl, sim.grid.ny, sim.decomp.nzl, sim.grid.ng);
  }
  const std::size_t cells = std::size_t(sim.decomp.nxl) * sim.grid.ny * sim.decomp.nzl;
  s->moments = RunningMoments(cells, s->names.size(), kPairs);
  s->next_sample = s->cfg.start;
  return s;
}

void sample_statistics(Simulation& sim, double eps_t) {
  FlowStatistics& s = *sim.statistics;
  const double t = sim.st.time;
  if (t < s.next_sample - eps_t) return;
  if (s.cfg.interval > 0)
    while (s.next_sample <= t + eps_t) s.next_sample += s.cfg.interval;
  const Grid& g = sim.grid;
  const Decomp& d = sim.decomp;
  const FlowState& st = sim.st;
  if (s.particles) {
    // Volume and volume flux of the particles per cell, spread as the coupling spreads them.
    const ParticleStore& p = sim.particles->dem->particles();
    auto volume = [&p](size_t i) { return 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i]; };
    particle_volume_fraction(g, d, p, s.particle_work[0]);
    particle_density(g, d, p, [&](size_t i) { return volume(i) * p.vel[i].x; }, s.particle_work[1]);
    particle_density(g, d, p, [&](size_t i) { return volume(i) * p.vel[i].y; }, s.particle_work[2]);
    particle_density(g, d, p, [&](size_t i) { return volume(i) * p.vel[i].z; }, s.particle_work[3]);
  }
  RunningMoments& m = s.moments;
  m.begin_sample();
  std::vector<double> x(m.quantities);
  const int fp = first_particle_quantity(s);
  std::size_t point = 0;
  for (int k = 0; k < d.nzl; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < d.nxl; ++i, ++point) {
        x[kU] = 0.5 * (st.u(i, j, k) + st.u(i - 1, j, k));
        x[kV] = 0.5 * (st.v(i, j, k) + st.v(i, j - 1, k));
        x[kW] = 0.5 * (st.w(i, j, k) + st.w(i, j, k - 1));
        x[kP] = st.p(i, j, k);
        x[kNut] = st.nu_t(i, j, k);
        for (int c = 0; c < s.n_scalars; ++c) x[std::size_t(kFirstScalar + c)] = st.c[std::size_t(c)](i, j, k);
        if (s.particles)
          for (int q = 0; q < 4; ++q) x[std::size_t(fp + q)] = s.particle_work[std::size_t(q)](i, j, k);
        m.add(point, x.data());
      }
  if (s.first_time < 0) s.first_time = t;
  s.last_time = t;
}

namespace {

// The pooled profiles: per profile and row j, the mean of every quantity and the covariance of
// every pair over the selected cells (global; collective).
struct Profiles {
  std::vector<double> x;  // the station, or the domain's centre where x is averaged
  std::vector<std::vector<double>> mean, cov;  // [profile][j * quantities + q], [profile][j * pairs + p]
};

Profiles pooled_profiles(const Simulation& sim) {
  const FlowStatistics& s = *sim.statistics;
  const RunningMoments& m = s.moments;
  const Grid& g = sim.grid;
  const Decomp& d = sim.decomp;
  const bool x_mean = sim.cfg.periodic(0);
  const bool span_mean = sim.cfg.periodic(2) || g.nz == 1;
  Profiles pr;
  std::vector<int> columns;  // global x cell of each profile; -1: every column
  if (x_mean) {
    pr.x.push_back(0.5 * g.lx);
    columns.push_back(-1);
  } else {
    for (double xs : s.cfg.stations) {
      pr.x.push_back(xs);
      columns.push_back(std::min(int(xs / g.dx), g.nx - 1));
    }
  }
  const int mid_k = std::min(int(0.5 * g.lz / g.dz), g.nz - 1);
  auto selected = [&](std::size_t prof, int i, int k) {
    const bool in_x = columns[prof] < 0 || d.i0 + i == columns[prof];
    return in_x && (span_mean || d.k0 + k == mid_k);
  };
  const double count = double(x_mean ? g.nx : 1) * double(span_mean ? g.nz : 1);  // cells per row
  const std::size_t nq = m.quantities, np = m.pairs.size(), ny = std::size_t(g.ny);
  const std::size_t nprof = pr.x.size();
  auto point = [&](int i, int j, int k) { return std::size_t(i) + std::size_t(d.nxl) * (std::size_t(j) + ny * std::size_t(k)); };
  // Pass 1: the means.
  std::vector<double> sums(nprof * ny * nq, 0.0);
  for (std::size_t q = 0; q < nprof; ++q)
    for (int k = 0; k < d.nzl; ++k)
      for (int i = 0; i < d.nxl; ++i) {
        if (!selected(q, i, k)) continue;
        for (int j = 0; j < g.ny; ++j)
          for (std::size_t c = 0; c < nq; ++c) sums[(q * ny + std::size_t(j)) * nq + c] += m.mean[point(i, j, k) * nq + c];
      }
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), int(sums.size()), MPI_DOUBLE, MPI_SUM, d.comm);
  for (double& v : sums) v /= count;
  // Pass 2: the co-moments about the pooled means.
  std::vector<double> co(nprof * ny * np, 0.0);
  const double n = double(m.samples);
  for (std::size_t q = 0; q < nprof; ++q)
    for (int k = 0; k < d.nzl; ++k)
      for (int i = 0; i < d.nxl; ++i) {
        if (!selected(q, i, k)) continue;
        for (int j = 0; j < g.ny; ++j) {
          const double* mean = &m.mean[point(i, j, k) * nq];
          const double* pooled = &sums[(q * ny + std::size_t(j)) * nq];
          for (std::size_t p = 0; p < np; ++p) {
            const int a = m.pairs[p][0], b = m.pairs[p][1];
            co[(q * ny + std::size_t(j)) * np + p] +=
                m.comoment[point(i, j, k) * np + p] + n * (mean[a] - pooled[a]) * (mean[b] - pooled[b]);
          }
        }
      }
  MPI_Allreduce(MPI_IN_PLACE, co.data(), int(co.size()), MPI_DOUBLE, MPI_SUM, d.comm);
  for (double& v : co) v /= std::max(n, 1.0) * count;
  for (std::size_t q = 0; q < nprof; ++q) {
    pr.mean.emplace_back(sums.begin() + std::ptrdiff_t(q * ny * nq), sums.begin() + std::ptrdiff_t((q + 1) * ny * nq));
    pr.cov.emplace_back(co.begin() + std::ptrdiff_t(q * ny * np), co.begin() + std::ptrdiff_t((q + 1) * ny * np));
  }
  return pr;
}

// A covariance as written: the r.m.s. for a variance, the covariance itself otherwise.
double shown(std::size_t p, double cov) { return p < 3 ? std::sqrt(std::max(cov, 0.0)) : cov; }

void write_fields(const Simulation& sim, const std::string& folder, const std::string& tag) {
  const FlowStatistics& s = *sim.statistics;
  const RunningMoments& m = s.moments;
  const std::size_t cells = m.points, nq = m.quantities;
  std::vector<VtkArray> arrays;
  auto vector_of = [&](const std::string& name, auto value) {
    VtkArray a{name, 3, std::vector<float>(3 * cells)};
    for (std::size_t c = 0; c < cells; ++c)
      for (int q = 0; q < 3; ++q) a.data[3 * c + std::size_t(q)] = float(value(c, q));
    arrays.push_back(std::move(a));
  };
  auto scalar_of = [&](const std::string& name, auto value) {
    VtkArray a{name, 1, std::vector<float>(cells)};
    for (std::size_t c = 0; c < cells; ++c) a.data[c] = float(value(c));
    arrays.push_back(std::move(a));
  };
  vector_of("velocity_mean", [&](std::size_t c, int q) { return m.mean[c * nq + std::size_t(q)]; });
  vector_of("velocity_rms", [&](std::size_t c, int q) { return shown(std::size_t(q), m.covariance(c, std::size_t(q))); });
  vector_of("reynolds_shear_stress", [&](std::size_t c, int q) { return m.covariance(c, 3 + std::size_t(q)); });
  scalar_of("pressure_mean", [&](std::size_t c) { return m.mean[c * nq + kP]; });
  scalar_of("nu_t_mean", [&](std::size_t c) { return m.mean[c * nq + kNut]; });
  for (int q = 0; q < s.n_scalars; ++q)
    scalar_of(s.names[std::size_t(kFirstScalar + q)] + "_mean",
              [&](std::size_t c) { return m.mean[c * nq + std::size_t(kFirstScalar + q)]; });
  if (s.particles) {
    const std::size_t fp = std::size_t(first_particle_quantity(s));
    scalar_of("particle_volume_fraction_mean", [&](std::size_t c) { return m.mean[c * nq + fp]; });
    vector_of("particle_velocity_mean", [&](std::size_t c, int q) {
      const double eps = m.mean[c * nq + fp];
      return eps > 0 ? m.mean[c * nq + fp + 1 + std::size_t(q)] / eps : 0.0;
    });
  }
  write_rectilinear(sim.grid, sim.decomp, folder, "fields_" + tag, arrays);
}

}  // namespace

void write_statistics(const Simulation& sim, const std::string& run_dir, const std::string& tag) {
  const FlowStatistics& s = *sim.statistics;
  const Decomp& d = sim.decomp;
  const std::string folder = run_dir + "/statistics";
  on_every_rank(d.comm, [&] {
    if (d.rank == 0) fs::create_directories(folder);
  });
  if (s.cfg.fields) write_fields(sim, folder, tag);
  const Profiles pr = pooled_profiles(sim);
  if (pr.x.empty()) return;
  on_every_rank(d.comm, [&] {
    if (d.rank != 0) return;
    const Grid& g = sim.grid;
    const RunningMoments& m = s.moments;
    const std::size_t nq = m.quantities, np = m.pairs.size();
    std::ostringstream o;
    o.precision(15);
    const bool x_mean = sim.cfg.periodic(0), span_mean = sim.cfg.periodic(2) || g.nz == 1;
    o << "# time statistics at t = " << sim.st.time << " s, tag " << tag << ": " << m.samples << " samples from t = "
      << s.first_time << " to " << s.last_time << " s; "
      << (x_mean ? "averaged over x (periodic)" : "at the stations (x)") << ", "
      << (span_mean ? "over z" : "at mid-span") << "; rms and covariances about the mean (1/N)\n";
    o << "x,y,u_mean,v_mean,w_mean,p_mean,nu_t_mean";
    for (std::size_t p = 0; p < np; ++p) o << "," << kPairNames[p];
    for (int q = 0; q < s.n_scalars; ++q) o << "," << s.names[std::size_t(kFirstScalar + q)] << "_mean";
    if (s.particles) o << ",particle_volume_fraction,particle_u,particle_v,particle_w";
    o << "\n";
    const std::size_t fp = std::size_t(first_particle_quantity(s));
    for (std::size_t q = 0; q < pr.x.size(); ++q)
      for (int j = 0; j < g.ny; ++j) {
        const double* mean = &pr.mean[q][std::size_t(j) * nq];
        const double* cov = &pr.cov[q][std::size_t(j) * np];
        o << pr.x[q] << "," << g.yc[j];
        for (int c = 0; c < kFirstScalar; ++c) o << "," << mean[c];
        for (std::size_t p = 0; p < np; ++p) o << "," << shown(p, cov[p]);
        for (int c = 0; c < s.n_scalars; ++c) o << "," << mean[kFirstScalar + c];
        if (s.particles) {
          const double eps = mean[fp];
          o << "," << eps;
          for (std::size_t c = 1; c <= 3; ++c) o << "," << (eps > 0 ? mean[fp + c] / eps : 0.0);
        }
        o << "\n";
      }
    write_file_atomic(folder + "/profiles_" + tag + ".csv", o.str());
  });
}

std::string statistics_summary_json(const FlowStatistics& s) {
  std::ostringstream o;
  o.precision(12);
  o << "{\"start\": " << s.cfg.start << ", \"interval\": " << s.cfg.interval << ", \"samples\": " << s.moments.samples;
  if (s.moments.samples > 0) o << ", \"first_sample_time\": " << s.first_time << ", \"last_sample_time\": " << s.last_time;
  o << "}";
  return o.str();
}

namespace {

constexpr char kMagic[8] = {'T', 'U', 'R', 'B', 'S', 'T', '0', '1'};

std::string state_file(const std::string& dir, int rank) {
  char b[40];
  std::snprintf(b, sizeof b, "/statistics_%04d.bin", rank);
  return dir + b;
}

}  // namespace

void write_statistics_state(const Simulation& sim, const std::string& checkpoint_dir) {
  const FlowStatistics& s = *sim.statistics;
  const Decomp& d = sim.decomp;
  write_binary_durable(state_file(checkpoint_dir, d.rank), [&](std::ostream& file) {
    BinaryWriter w{file};
    file.write(kMagic, sizeof kMagic);
    for (int v : {d.i0, d.nxl, d.k0, d.nzl, sim.grid.ny}) w.put(std::int32_t(v));
    w.put(std::uint64_t(s.names.size()));
    for (const std::string& n : s.names) w.put_str(n);
    w.put(std::int64_t(s.moments.samples));
    w.put(s.next_sample);
    w.put(s.first_time);
    w.put(s.last_time);
    w.put_vec(s.moments.mean);
    w.put_vec(s.moments.comoment);
  });
}

void read_statistics_state(Simulation& sim, const std::string& checkpoint_dir) {
  FlowStatistics& s = *sim.statistics;
  const Decomp& d = sim.decomp;
  const Grid& g = sim.grid;
  RunningMoments& m = s.moments;
  const std::size_t nq = m.quantities, np = m.pairs.size();
  for (int writer = 0; fs::exists(state_file(checkpoint_dir, writer)); ++writer) {
    const std::string path = state_file(checkpoint_dir, writer);
    BinaryReader r{std::ifstream(path, std::ios::binary), path};
    char magic[8];
    r.f.read(magic, sizeof magic);
    if (!r.f || !std::equal(magic, magic + 8, kMagic)) throw CorruptFile(path + " is not a turbid statistics file");
    const int i0 = r.get<std::int32_t>(), nxl = r.get<std::int32_t>(), k0 = r.get<std::int32_t>(),
              nzl = r.get<std::int32_t>(), ny = r.get<std::int32_t>();
    std::vector<std::string> names;
    const auto n_names = r.get<std::uint64_t>();
    if (n_names > 1 << 20) throw CorruptFile(path + " is corrupt: " + std::to_string(n_names) + " quantities");
    for (std::uint64_t q = 0; q < n_names; ++q) names.push_back(r.get_str());
    if (names != s.names)
      throw std::runtime_error(path + " holds the statistics of other quantities (scalars or particles differ)");
    if (ny != g.ny || i0 < 0 || nxl < 0 || k0 < 0 || nzl < 0 || i0 + nxl > g.nx || k0 + nzl > g.nz)
      throw std::runtime_error(path + ": its block does not fit this grid");
    const long samples = long(r.get<std::int64_t>());
    const double next = r.get<double>(), first = r.get<double>(), last = r.get<double>();
    const std::vector<double> mean = r.get_vec(), co = r.get_vec();
    const std::size_t cells = std::size_t(nxl) * std::size_t(ny) * std::size_t(nzl);
    if (mean.size() != cells * nq || co.size() != cells * np) throw CorruptFile(path + " is corrupt: array sizes");
    if (writer == 0) {
      m.samples = samples;
      s.next_sample = next;
      s.first_time = first;
      s.last_time = last;
    }
    // The cells of this rank's block that the writer held.
    for (int k = std::max(k0, d.k0); k < std::min(k0 + nzl, d.k0 + d.nzl); ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = std::max(i0, d.i0); i < std::min(i0 + nxl, d.i0 + d.nxl); ++i) {
          const std::size_t from = std::size_t(i - i0) + std::size_t(nxl) * (std::size_t(j) + std::size_t(ny) * std::size_t(k - k0));
          const std::size_t to = std::size_t(i - d.i0) + std::size_t(d.nxl) * (std::size_t(j) + std::size_t(ny) * std::size_t(k - d.k0));
          std::copy_n(&mean[from * nq], nq, &m.mean[to * nq]);
          std::copy_n(&co[from * np], np, &m.comoment[to * np]);
        }
  }
}

}  // namespace turbid
