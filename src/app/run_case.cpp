// The run driver of every case (flow, flow with particles, particles alone): output folder,
// start or restart, the time loop with diagnostics, snapshots, checkpoints, progress, signal and
// blow-up handling, and the summary.
#include "app/run_case.hpp"
#include "app/memory_check.hpp"

#include <algorithm>
#include <csignal>
#include <fftw3.h>
#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "solver/simulation.hpp"
#include "core/config.hpp"
#include "core/binary_io.hpp"
#include "core/config_reader.hpp"
#include "core/timer.hpp"
#include "coupling/particles_setup.hpp"
#include "diagnostics/diagnostics.hpp"
#include "diagnostics/particle_diagnostics.hpp"
#include "diagnostics/sediment_diagnostics.hpp"
#include "diagnostics/statistics.hpp"
#include "flow/outflow.hpp"
#include "io/checkpoint.hpp"
#include "io/collective.hpp"
#include "io/timeseries.hpp"
#include "io/vtk.hpp"
#include "parallel/decomp.hpp"
#include "particles/dem_output.hpp"

namespace fs = std::filesystem;

namespace turbid {

namespace {

int largest_prime_factor(int n) {
  int p = 1;
  for (int f = 2; f * f <= n; ++f)
    while (n % f == 0) {
      p = f;
      n /= f;
    }
  return n > 1 ? std::max(p, n) : p;
}

// The nearest even length whose prime factors are 2, 3, 5 and 7 only (even lengths take the
// solver's complex-FFT path, see line_transform.hpp).
int smooth_length_near(int n) {
  for (int d = 0;; ++d)
    for (int m : {n - d, n + d})
      if (m >= 4 && m % 2 == 0 && largest_prime_factor(m) <= 7) return m;
}

// The one piece of file-scope state: a signal handler can only talk through a sig_atomic_t.
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int s) { g_signal = s; }

// A velocity scale for the first time step and the blow-up limit: inflow speed, buoyancy speed
// sqrt(g R c H) of every scalar, initial velocity and noise.
double velocity_scale(const Config& c) {
  double u = std::abs(c.initial_velocity[0]) + std::abs(c.initial_velocity[1]) + std::abs(c.initial_velocity[2]) +
             c.perturbation;
  const auto ref = scalar_reference(c);
  for (size_t s = 0; s < c.scalars.size(); ++s)
    u = std::max(u, std::sqrt(std::abs(c.gravity * c.scalars[s].excess_density_ratio * ref[s]) * c.ly));
  for (const FaceConfig& f : c.faces)
    for (const Patch& p : f.patches)
      if (p.type == FaceType::Inflow) u = std::max(u, p.velocity * (p.profile == "parabolic" ? 1.5 : 1.0));
  return u > 0 ? u : 1e-3;
}

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--:--";
  char b[32];
  const long t = long(s);
  std::snprintf(b, sizeof b, "%02ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return b;
}

int size_of(MPI_Comm comm) {
  int n = 1;
  MPI_Comm_size(comm, &n);
  return n;
}

// $TURBID_FFT_PLANS (a folder; "off" disables the cache) or ~/.cache/turbid.
std::string fft_plan_cache_file(int rank, int size) {
  std::string dir;
  if (const char* e = std::getenv("TURBID_FFT_PLANS")) {
    if (std::string(e) == "off") return "";
    dir = e;
  } else if (const char* home = std::getenv("HOME")) {
    dir = std::string(home) + "/.cache/turbid";
  } else {
    return "";
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return "";
  char b[64];
  std::snprintf(b, sizeof b, "/fftw_plans_%d_of_%d.txt", rank, size);
  return dir + b;
}

void save_fft_plan_cache(const std::string& path) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  if (fftw_export_wisdom_to_filename(tmp.c_str())) {
    std::error_code ec;
    fs::rename(tmp, path, ec);  // atomic: concurrent runs never see a half-written file
  }
}

std::string sample_tag(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "t%09.3f", t);
  return b;
}


// Picks and creates the run folder on rank 0 (prepare_run_dir) and claims it for this run (lock);
// everyone learns it, or the error: a folder taken or in use is bad input (exit 2), one that
// cannot be created or written a failure (exit 1, with the system's reason).
std::string open_run_dir(const RunOptions& o, MPI_Comm comm, int rank, RunLock& lock) {
  std::string dir;
  on_every_rank(comm, [&] {
    if (rank != 0) return;
    try {
      dir = prepare_run_dir(o);
    } catch (const fs::filesystem_error& e) {
      throw std::runtime_error("cannot create the output folder " + e.path1().string() + ": " + e.code().message());
    }
    lock.claim(dir);
  });
  return broadcast_string(dir, comm, 0);
}

// A word for a shell command line: an override such as grid.cells=[64,16,1] is a glob pattern
// unquoted.
std::string shell_word(const std::string& s) {
  const char* plain = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=./,:@%";
  if (!s.empty() && s.find_first_not_of(plain) == std::string::npos) return s;
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

// The command that continues a run from its checkpoint: the case file with every --set of the run
// (--restart RUN alone would do too), on the same rank count (one checkpoint file per rank).
std::string restart_command(const RunOptions& opt, const std::string& program, int ranks, const std::string& dir) {
  std::string cmd = ranks > 1 ? "mpiexec -n " + std::to_string(ranks) + " " : "";
  cmd += shell_word(program) + " run";
  if (opt.original_case.empty()) cmd += " " + shell_word(opt.case_path);  // else: the checkpoint's own case
  for (const std::string& s : opt.overrides) cmd += " --set " + shell_word(s);
  return cmd + " --restart " + shell_word(dir + "/checkpoint");
}

// Keys a restart may change freely: how long and how the run is stepped, output and diagnostics,
// the process grid (a checkpoint that does not fit it is refused on its own).
bool restart_may_change(const std::string& key) {
  for (const char* free : {"time.", "output.", "diagnostics.", "statistics.", "grid.ranks", "grid.sweep_cache_kib", "grid.check_memory"})
    if (key.rfind(free, 0) == 0) return true;
  return false;
}

// The keys of the physics and the grid in which the resolved configuration `now` differs from
// the one stored with the checkpoint: refused (ConfigError naming the first) unless allowed.
void check_restart_changes(const toml::table& now, const RunOptions& opt, const Log& log) {
  const std::string stored_file = checkpoint_case_file(opt.restart);
  if (stored_file.empty()) return;  // an older checkpoint: nothing to compare with
  const auto before = flatten_toml(parse_case_file(stored_file)), after = flatten_toml(now);
  std::vector<std::string> changed;
  auto value = [](const std::map<std::string, std::string>& m, const std::string& k) {
    const auto it = m.find(k);
    return it == m.end() ? std::string("(absent)") : it->second;
  };
  for (const auto& m : {before, after})
    for (const auto& [k, v] : m)
      if (!restart_may_change(k) && value(before, k) != value(after, k) &&
          std::find(changed.begin(), changed.end(), k) == changed.end())
        changed.push_back(k);
  if (changed.empty()) return;
  if (opt.allow_changes) {
    for (const std::string& k : changed)
      log.warn("the restart changes %s: %s in the checkpoint's run, %s now (--allow-changes)\n", k.c_str(),
               value(before, k).c_str(), value(after, k).c_str());
    return;
  }
  std::string also;
  for (size_t q = 1; q < changed.size(); ++q) also += (q > 1 ? ", " : "") + changed[q];
  throw ConfigError("key '" + changed[0] + "': " + value(after, changed[0]) + " here, " + value(before, changed[0]) +
                    " in the run the checkpoint comes from" + (also.empty() ? "" : " (also changed: " + also + ")") +
                    "; a restart continues that run: give its --set overrides (or --restart RUN alone, which takes "
                    "the run's own configuration), or --allow-changes to change it");
}

}  // namespace

// The process grid make_decomp will build for this grid and rank count (its own rules,
// resolve_process_grid), checked before the run folder is touched.
void check_process_grid(const Config& c, int size, const FlowParticles* particles) {
  int px = c.px, pz = c.pz;
  const std::string why = resolve_process_grid(make_grid(c), size, px, pz);
  if (why.empty()) {
    const std::string halo = particles ? check_particle_halo(*particles, make_grid(c), c, px, pz) : "";
    if (!halo.empty())
      throw ConfigError("key 'grid.ranks': the process grid " + std::to_string(px) + " x " + std::to_string(pz) +
                        " on " + std::to_string(size) + " rank(s): " + halo);
    return;
  }
  if (c.px > 0 || c.pz > 0)
    throw ConfigError("key 'grid.ranks': grid.ranks = [" + std::to_string(c.px) + ", " + std::to_string(c.pz) + "] asks for " +
                      why);
  throw ConfigError("key 'grid.cells': too small for " + std::to_string(size) + " ranks: the automatic choice, " + why +
                    "; run on fewer ranks or set grid.ranks");
}

int run_case(toml::table& doc, const RunOptions& opt, MPI_Comm comm, const std::string& program) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  Log log{rank, opt.quiet, nullptr};
  // Bad input throws ConfigError before anything is written: the case, the process grid, and on
  // a restart the checkpoint, which is read before its run folder is touched (a restart that
  // does not fit must leave that run's config.resolved.toml as it was).
  Config cfg = parse_config(doc);
  std::optional<FlowParticles> particle_case;
  if (cfg.particles) particle_case = read_flow_particles(doc, cfg);
  if (particle_case && cfg.px == 0 && cfg.pz == 0)  // grid.ranks not given
    particle_process_grid(*particle_case, make_grid(cfg), cfg, size_of(comm), cfg.px, cfg.pz);
  check_process_grid(cfg, size_of(comm), particle_case ? &*particle_case : nullptr);
  check_memory(cfg, particle_case ? &*particle_case : nullptr, comm);
  const bool restarted = !opt.restart.empty();
  if (restarted) check_restart_changes(doc, opt, log);
  RunOptions out_opt = opt;
  if (restarted) {
    std::string missing;
    if (rank == 0 && !fs::is_directory(opt.restart) && !fs::is_directory(opt.restart + ".old"))
      missing = "--restart " + opt.restart + ": no such checkpoint folder (RUN/checkpoint)";
    missing = broadcast_string(missing, comm, 0);
    if (!missing.empty()) throw ConfigError(missing);
    if (out_opt.output_dir.empty()) {
      fs::path cp = fs::path(opt.restart).lexically_normal();
      if (!cp.has_filename()) cp = cp.parent_path();  // RUN/checkpoint/ (a shell completes it so)
      out_opt.output_dir = cp.parent_path().empty() ? "." : cp.parent_path().string();
      out_opt.overwrite = true;  // a restart continues its own run folder
    }
  }
  // A fresh run takes its folder now, so that a taken one is refused before the set-up.
  const bool folder_existed = !out_opt.output_dir.empty() && fs::exists(out_opt.output_dir);
  RunLock lock;  // released when the run ends, however it ends
  std::string dir = restarted ? "" : open_run_dir(out_opt, comm, rank, lock);

  WallTimer setup_timer;
  // FFT plans: FFTW_MEASURE picks them by timing, so two runs could execute different (equally
  // exact) arithmetic. Plans measured once are kept in a per-machine cache and reused by every
  // later run, and a restart takes the plans saved with its checkpoint: runs and restarts of a
  // case are then bit-identical.
  const std::string plan_cache = fft_plan_cache_file(rank, size_of(comm));
  if (!plan_cache.empty()) fftw_import_wisdom_from_filename(plan_cache.c_str());
  if (!opt.restart.empty() && !import_fft_plans(opt.restart, rank))
    log.warn("no FFT plans saved with %s: the restart is exact to round-off, not bit for bit\n", opt.restart.c_str());
  auto sim_ptr = make_simulation(cfg, comm, log);
  if (!plan_cache.empty()) save_fft_plan_cache(plan_cache);
  Simulation& sim = *sim_ptr;
  if (particle_case) {
    sim.particles = make_flow_particles(*particle_case, sim.decomp, sim.grid);
    if (!cfg.particle_bins.empty()) sim.particles->dem->set_size_bins(cfg.particle_bins);
    couple_to_fluid(*sim.particles, sim.grid, sim.decomp, sim.st, cfg.density, cfg.nu * cfg.density);
    if (!restarted) {
      // The injections due at t = 0 and the first forces. An injection that does not fit is an
      // input error (on every rank alike): the folder this run made, still empty, goes again.
      try {
        sim.particles->dem->initialize();
      } catch (const ConfigError&) {
        std::error_code ec;
        lock.release();
        if (rank == 0 && !folder_existed) fs::remove(dir, ec);  // removes an empty folder only
        throw;
      }
    }
  }
  DemSystem* dem = sim.particles ? sim.particles->dem.get() : nullptr;
  if (cfg.statistics.enabled) sim.statistics = make_statistics(sim);
  RunProgress prog;
  if (restarted) {
    // Every rank reads its file; a checkpoint that does not fit (grid, ranks, process grid,
    // scalars) is reported once, with the reason of the lowest rank that failed: rank 0 reads
    // the rank count in its header, where a higher rank would only find its file missing.
    std::string error;
    int corrupt = 0;  // a damaged file, not one of another run: the hint about rank counts would mislead
    try {
      read_checkpoint(sim, prog, opt.restart);
    } catch (const CorruptFile& e) {
      error = e.what();
      corrupt = 1;
    } catch (const std::exception& e) {
      error = e.what();
    }
    const int size = size_of(comm), mine = error.empty() ? size : rank;
    int first = size;
    MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
    if (first < size) {
      MPI_Bcast(&corrupt, 1, MPI_INT, first, comm);
      throw ConfigError("--restart " + opt.restart + ": " + broadcast_string(error, comm, first) +
                        (corrupt ? std::string(" (the checkpoint is damaged: restart from an earlier copy of the run)")
                                 : std::string(" (continue with --restart RUN alone, or give the case file the run's "
                                               "--set overrides, on the rank count of the original run)")));
    }
    dir = open_run_dir(out_opt, comm, rank, lock);
  }
  // The first part's resolved configuration stays config.resolved.toml; each restart adds
  // config.resolved.partN.toml (N = 2, 3, ...).
  std::string resolved = dir + "/config.resolved.toml";
  for (int part = 2; restarted && fs::exists(resolved); ++part)
    resolved = dir + "/config.resolved.part" + std::to_string(part) + ".toml";
  on_every_rank(comm, [&] {
    if (rank == 0) write_file_atomic(resolved, to_toml_string(doc));
  });
  // run.log: what the terminal shows (also under -q), appended to by each restart.
  std::string command_line;
  for (const std::string& w : opt.command_line) {
    if (!command_line.empty()) command_line += ' ';
    command_line += shell_word(w);
  }
  const std::time_t start_time = std::time(nullptr);
  char start_utc[32];
  std::strftime(start_utc, sizeof start_utc, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&start_time));
  prog.resolved_config = to_toml_string(doc);
  prog.origin = "case=" + (opt.original_case.empty() ? opt.case_path : opt.original_case) + "\nversion=" +
                TURBID_VERSION + "\nrevision=" + TURBID_GIT_REVISION + "\ncommand=" + command_line + "\n";
  if (!log.open_file(dir + "/run.log", restarted)) log.warn("cannot write %s/run.log\n", dir.c_str());
  if (log.file)
    std::fprintf(log.file.get(), "# %s: turbid %s (revision %s), %d rank(s): %s\n", start_utc, TURBID_VERSION,
                 TURBID_GIT_REVISION, size_of(comm), command_line.c_str());
  for (const std::string& w : cfg.warnings) log.warn("%s\n", w.c_str());
  const Grid& g = sim.grid;
  const bool fluid = cfg.solve_fluid;
  if (fluid)
    log.info("turbid %s: %d x %d x %d cells (%.3g M) on %d rank(s) (%d x %d), LES %s, %zu scalar(s)\n", TURBID_VERSION,
             g.nx, g.ny, g.nz, g.cells() / 1e6, sim.decomp.size, sim.decomp.px, sim.decomp.pz, cfg.les_model.c_str(),
             cfg.scalars.size());
  else
    log.info("turbid %s: particles only (fluid.solve = false) in %.4g x %.4g x %.4g m, on %d rank(s) (%d x %d blocks of "
             "the %d x %d grid columns)\n", TURBID_VERSION, g.lx, g.ly, g.lz, sim.decomp.size, sim.decomp.px,
             sim.decomp.pz, g.nx, g.nz);
  log.info("output: %s\n", dir.c_str());
  // FFTW is fast for lengths made of small primes; a large prime factor makes every pressure
  // solve several times slower (measured: a DCT of 1211 = 7 x 173 points costs ~5x one of 1200
  // or 1215; 31 points cost ~1.5x 30 or 32, not worth a warning).
  for (int axis : {0, 2}) {
    if (!fluid) break;
    const int n = axis == 0 ? g.nx : g.nz;
    const int p = largest_prime_factor(n);
    if (n > 1 && p > 31)
      log.warn("grid.cells[%d] = %d has the prime factor %d: the FFT pressure solve is slow for it; a length "
               "whose prime factors are all <= 7 (e.g. %d) is several times faster\n", axis, n, p, smooth_length_near(n));
  }
  for (const ScalarConfig& s : cfg.scalars)
    if (s.diameter > 0.0 || s.settling_velocity > 0.0)
      log.info("class %s: d = %.4g um, settling %s, w_s = %.4g m/s%s, R = %.5g%s\n", s.name.c_str(), s.diameter * 1e6,
               s.settling_law.c_str(), s.settling_velocity,
               s.hindered ? (" hindered (n = " + std::to_string(s.hindered_exponent) + ")").c_str() : "",
               s.excess_density_ratio, s.erosion ? ", erosion (Garcia-Parker)" : "");
  if (dem) {
    const DemCase& pc = particle_case->dem;
    const bool coupled = particle_case->coupling != "none";
    const bool two_way = particle_case->coupling == "two_way" || particle_case->coupling == "four_way";
    char step[96];
    if (std::isfinite(pc.dt_recommended))
      std::snprintf(step, sizeof step, "DEM step %.3g s (recommended <= %.3g s)", pc.settings.dt, pc.dt_recommended);
    else
      std::snprintf(step, sizeof step, "one DEM step per fluid step (every material is fixed)");
    log.info("particles: %zu injector(s), %zu material(s), diameters %.4g-%.4g mm, %s, coupling \"%s\"%s (%s)\n",
             pc.injectors.size(), pc.settings.materials.size(), 1e3 * pc.d_min, 1e3 * pc.d_max, step,
             particle_case->coupling.c_str(), particle_case->volume_filtered ? ", volume-filtered" : "",
             !coupled  ? "gravity, contacts and walls; no fluid forces"
             : two_way ? (particle_case->drag + " drag and buoyancy from the water, its reaction on the water" +
                          (particle_case->coupling == "four_way" ? ", collisions" : ", no collisions between particles"))
                             .c_str()
                       : (particle_case->drag + " drag and buoyancy from the water; no reaction, no collisions").c_str());
  }
  const double div0 = sim.max_initial_scalar_divergence;
  if (fluid) log.info("divergence after the initial projection: %.2e (relative)%s\n", div0, div0 < 1e-10 ? " ok" : "");
  if (!(div0 < 1e-10)) {
    log.warn("the initial projection left a divergence of %.3e: check the boundary conditions\n", div0);
    return 4;
  }

  if (restarted) log.info("restarted from %s at t = %.6g s, step %ld\n", opt.restart.c_str(), sim.st.time, sim.st.step);
  if (sim.statistics)
    log.info("statistics: from t = %g s, %s; %ld sample(s) so far (RUN/statistics/)\n", cfg.statistics.start,
             cfg.statistics.interval > 0 ? ("every " + std::to_string(cfg.statistics.interval) + " s").c_str() : "every step",
             sim.statistics->moments.samples);

  // ---- time series
  std::vector<std::string> cols{"time", "step", "dt"};
  if (fluid) cols.insert(cols.end(), {"front_position", "kinetic_energy"});
  for (const ScalarConfig& s : cfg.scalars)
    for (const char* q : {"suspended_", "inflow_", "outflow_", "deposited_", "eroded_", "bed_"}) cols.push_back(q + s.name);
  if (dem)
    for (const char* q : {"particles", "particle_mass", "particle_velocity_x", "particle_velocity_y",
                          "particle_velocity_z", "particle_kinetic_energy", "particle_rotational_energy",
                          "particle_potential_energy", "particle_contacts", "particle_wall_contacts",
                          "particle_max_overlap_ratio", "particles_injected", "particles_removed",
                          "particle_mass_removed"})
      cols.push_back(q);
  const size_t n_bins = dem ? dem->injected_mass_by_bin().size() : 0;
  for (size_t b = 0; b < n_bins; ++b)
    for (const char* q : {"particle_suspended_", "particle_bed_", "particle_injected_", "particle_removed_"})
      cols.push_back(q + particle_bin_name(cfg.particle_bins, b));
  const bool filtered = particle_case && particle_case->volume_filtered;
  if (filtered)
    for (const char* q : {"fluid_fraction", "superficial_velocity_x", "superficial_velocity_y", "superficial_velocity_z",
                          "pressure_drop"})
      cols.push_back(q);
  TimeSeries ts;  // rank 0 writes it; a failure there ends the run on every rank
  on_every_rank(comm, [&] { ts = TimeSeries(dir + "/timeseries.csv", cols, rank == 0, restarted); });
  const int front_s = cfg.front_scalar.empty() ? -1 : cfg.scalar_index(cfg.front_scalar);
  const auto ref = scalar_reference(cfg);
  // Returns in, out, deposited, eroded and the deposit inventory of the bed (which must equal
  // deposited - eroded) of scalar s, summed over the ranks.
  auto global_budget = [&](int s) {
    const ScalarBudget& b = sim.st.budget[s];
    return std::array<double, 5>{global_sum(sim.decomp, b.inflow), global_sum(sim.decomp, b.outflow),
                                 global_sum(sim.decomp, b.deposited), global_sum(sim.decomp, b.eroded),
                                 deposit_inventory(sim, s)};
  };
  // The budget's initial inventory is the one of the original start, which a checkpoint holds
  // (format 04 on). One of an older format is recovered from the budget (suspended = initial + in
  // - out - deposited + eroded), which folds the error accumulated so far into it: the budget's
  // error then counts from the restart.
  std::vector<double>& initial_inventory = prog.initial_inventory;
  if (initial_inventory.empty()) {
    if (restarted && !cfg.scalars.empty()) log.info("the checkpoint predates format 04: the sediment budget's error counts from this restart\n");
    for (size_t s = 0; s < cfg.scalars.size(); ++s) {
      initial_inventory.push_back(scalar_inventory(sim, int(s)));
      if (restarted) {
        const auto b = global_budget(int(s));
        initial_inventory[s] -= b[0] - b[1] - b[2] + b[3];
      }
    }
  }
  double c_edge = 0.0;  // top of the current for the depth averages (sediment_diagnostics.hpp)
  for (double r : ref) c_edge += cfg.front_threshold * r;
  const bool settling_classes = !sim.sediment.settling.empty();
  auto sample = [&](const std::string& tag) {
    if (fluid) write_sediment_sample(sim, dir, tag, c_edge);
    const std::vector<uint8_t> bed = dem ? particles_on_bed(*dem, cfg.particle_bed_speed) : std::vector<uint8_t>{};
    if (fluid && n_bins > 0) write_particle_sample(sim, dir, tag, bed);
    if (fluid && dem) write_particle_positions(sim, dir, tag, bed);
    if (fluid && (settling_classes || dem)) write_bed_sample(sim, dir, tag, bed, cfg.bed_porosity);
    if (sim.statistics) write_statistics(sim, dir, tag);
  };

  double front = cfg.front_origin;
  // Time of the last row written (the final row is not written twice at one time); a front case
  // keeps its rows' times across a restart.
  double last_row_time = prog.front_t.empty() ? -1.0 : prog.front_t.back();
  auto diagnostics_row = [&]() {
    last_row_time = sim.st.time;
    if (front_s >= 0) {
      front = front_position(depth_averaged_profile(sim, front_s), g.dx, cfg.front_threshold * ref[front_s],
                             cfg.front_origin);
      prog.front_t.push_back(sim.st.time);
      prog.front_x.push_back(front);
    }
    std::vector<double> row{sim.st.time, double(sim.st.step), sim.st.dt};
    if (fluid) row.insert(row.end(), {front, kinetic_energy(sim)});
    for (size_t s = 0; s < cfg.scalars.size(); ++s) {
      const auto b = global_budget(int(s));
      row.push_back(scalar_inventory(sim, int(s)));
      row.insert(row.end(), b.begin(), b.end());
    }
    if (dem) {
      const DemTotals t = dem->totals();
      row.insert(row.end(), {double(t.particles), t.mass, t.mean_velocity.x, t.mean_velocity.y, t.mean_velocity.z,
                             t.kinetic_energy, t.rotational_energy, t.potential_energy, double(t.contacts),
                             double(t.wall_contacts), t.max_overlap_ratio, double(t.injected), double(t.removed),
                             t.removed_mass});
    }
    if (n_bins > 0) {
      const ParticleBinBudget pb = particle_bin_budget(*dem, cfg.particle_bed_speed);
      for (size_t b = 0; b < n_bins; ++b) row.insert(row.end(), {pb.suspended[b], pb.bed[b], pb.injected[b], pb.removed[b]});
    }
    if (filtered) {  // volume means over the domain: eps, and eps u on the velocity nodes
      const FluidFraction& ff = sim.particles->fraction;
      const Field& ep = sim.particles->eps_p_end;
      double m[4] = {0, 0, 0, 0};
      for (int k = 0; k < sim.decomp.nzl; ++k)
        for (int j = 0; j < g.ny; ++j)
          for (int i = 0; i < sim.decomp.nxl; ++i) {
            const double vol = g.dx * g.dyf[j] * g.dz;
            m[0] += vol * (sim.st.step > 0 ? 1.0 - ep(i, j, k) : 1.0);
            m[1] += vol * ff.u(i, j, k) * sim.st.u(i, j, k);
            m[2] += vol * ff.v(i, j, k) * sim.st.v(i, j, k);
            m[3] += vol * ff.w(i, j, k) * sim.st.w(i, j, k);
          }
      const double volume = g.lx * g.ly * g.lz;
      for (double q : m) row.push_back(global_sum(sim.decomp, q) / volume);
      // The pressure drop down the vertical axis from the bottom face to the top face, mean over
      // the columns: the physical gradient is grad(p) / eps on the faces (projection.hpp),
      // summed between the centres, the half cells at the ends at the gradient next to them.
      const Field& p = sim.st.p;
      double drop = 0.0;
      const bool x_up = cfg.vertical == "x";
      for (int k = 0; k < sim.decomp.nzl; ++k)
        for (int j = 0; j < g.ny; ++j)
          for (int i = 0; i < sim.decomp.nxl; ++i) {
            const int gi = sim.decomp.i0 + i, n = x_up ? g.nx : g.ny, c = x_up ? gi : j;
            if (c >= n - 1) continue;  // the faces between centres c and c + 1
            const double d = x_up ? (p(i, j, k) - p(i + 1, j, k)) / ff.u(i, j, k)
                                  : (p(i, j, k) - p(i, j + 1, k)) / ff.v(i, j, k);
            drop += d * ((c == 0 ? 1.5 : 1.0) + (c == n - 2 ? 0.5 : 0.0));
          }
      row.push_back(cfg.density * global_sum(sim.decomp, drop) / (x_up ? double(g.ny) * g.nz : double(g.nx) * g.nz));
    }
    on_every_rank(comm, [&] { ts.row(row); });
  };
  SnapshotIndex snaps{prog.snapshot_files};
  std::unique_ptr<ParticleWriter> particle_writer;
  if (dem) {
    particle_writer = std::make_unique<ParticleWriter>(dir, sim.particles->comm);
    particle_writer->resume(prog.snapshots_written, prog.particle_snapshot_files);
  }
  long snapshot_step = -1;  // step of this process's last snapshot (the index lives on rank 0 only)
  auto snapshot = [&]() {
    if (fluid) write_snapshot(sim, dir, prog.snapshots_written, snaps);
    ++prog.snapshots_written;
    prog.snapshot_files = snaps.entries;
    if (particle_writer) {  // particles.pvd beside fields.pvd, at the same times
      const bool coupled = particle_case->coupling != "none";
      particle_writer->write(dem->particles(), sim.st.time, coupled ? &dem->fluid() : nullptr, cfg.nu);
      prog.particle_snapshot_files = particle_writer->index();
    }
    snapshot_step = sim.st.step;
  };

  const double eps_t = 1e-12 * cfg.t_end;
  auto samples_due = [&]() {
    while (prog.samples_done < int(cfg.sample_times.size()) && sim.st.time >= cfg.sample_times[prog.samples_done] - eps_t)
      sample(sample_tag(cfg.sample_times[prog.samples_done++]));
  };
  if (!restarted) {
    diagnostics_row();
    samples_due();
    prog.next_output = cfg.output_interval;
    prog.next_snapshot = cfg.snapshot_interval;
    prog.next_checkpoint = cfg.checkpoint_interval;
    if (cfg.snapshot_interval > 0) snapshot();
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const double u_ref = velocity_scale(cfg);
  const double h_min = std::min({g.dx, *std::min_element(g.dyf.v.begin() + g.ng, g.dyf.v.end() - g.ng),
                                 g.nz > 1 ? g.dz : 1e300});
  double dt_prev = sim.st.dt > 0 ? sim.st.dt : 0.2 * cfg.cfl * h_min / u_ref;
  WallTimer wall, progress_timer;
  const std::clock_t cpu0 = std::clock();
  const long step0 = sim.st.step;
  log.info("set-up %.2f s; running to t = %g s\n", setup_timer.seconds(), cfg.t_end);
  int status = 0;
  std::string stop_reason = "finished";
  double particle_steps = 0.0;  // this rank's particles times DEM steps

  while (sim.st.time < cfg.t_end - eps_t && (cfg.max_steps < 0 || sim.st.step < cfg.max_steps)) {
    double dt = !fluid ? 0.0 : cfg.dt_fixed > 0 ? cfg.dt_fixed : std::min(stable_dt(sim), 1.1 * dt_prev);
    if (fluid && dem && cfg.dt_fixed <= 0)
      dt = std::min({dt, particle_dt_limit(*dem, g), exchange_dt_limit(*sim.particles, g, sim.decomp, cfg.density)});
    if (fluid && cfg.dt_fixed > 0) {
      const double limit = stable_dt(sim);
      if (dt > limit * 1.0000001 && sim.st.step == step0)
        log.warn("time.dt = %g s is above the stable limit %g s (cfl %g); the run may blow up\n", dt, limit, cfg.cfl);
    }
    if (sim.st.time + dt > cfg.t_end) dt = cfg.t_end - sim.st.time;
    // A remainder of round-off (a fixed step summed 1e5 times) is no step: its pressure, the
    // potential over a vanishing dt, would be noise.
    if (fluid && cfg.t_end - sim.st.time < 1e-6 * dt_prev) break;
    const double particles_before = dem ? double(dem->particles().n_local) : 0.0;
    const long dem_steps_before = dem ? dem->steps() : 0;
    if (!fluid) {
      // Particles alone: runs of DEM steps (the kicks between steps fused) to the next output,
      // checkpoint or the end, and at most to the next multiple of 200 steps, so that a run
      // stopped and restarted there repeats the straight one bit for bit; the run's step counts
      // DEM steps.
      double next = std::min(cfg.t_end, prog.next_output);
      if (cfg.snapshot_interval > 0) next = std::min(next, prog.next_snapshot);
      if (cfg.checkpoint_interval > 0) next = std::min(next, prog.next_checkpoint);
      const double h = dem->settings().dt;
      long n = std::clamp(long(std::ceil((next - sim.st.time) / h - 1e-9)), 1L, 200 - sim.st.step % 200);
      if (cfg.max_steps >= 0) n = std::min(n, cfg.max_steps - sim.st.step);
      dem->advance_steps(n, h);
      sim.st.time = dem->time();
      sim.st.step = dem->steps();
      sim.st.dt = h;
    } else {
      if (dem) {  // DEM sub-steps over the fluid step, feeling the fluid at t; their reaction (two-way)
        start_particle_source(*sim.particles, g, sim.decomp, sim.st.p);
        dem->advance(dt);
        finish_particle_source(*sim.particles, g, sim.decomp, cfg.density, dt);
      }
      advance(sim, dt);
    }
    dt_prev = sim.st.dt;
    if (dem)
      particle_steps += 0.5 * (particles_before + double(dem->particles().n_local)) * double(dem->steps() - dem_steps_before);

    // Health check every 10 steps, and always before anything is written, so that a checkpoint
    // never holds a blown-up state.
    const bool checkpoint_due = cfg.checkpoint_interval > 0 && sim.st.time >= prog.next_checkpoint - eps_t;
    if (fluid && (sim.st.step % 10 == 0 || sim.st.time >= prog.next_output - eps_t || checkpoint_due || g_signal)) {
      const Health h = health_check(sim, 1e3 * u_ref);
      if (!h.ok) {
        log.warn("blow-up at step %ld, t = %.6g s: |u|+|v|+|w| = %.3g m/s (limit %.3g) at x = %.4g, y = %.4g, z = %.4g m\n",
                 sim.st.step, sim.st.time, h.max_speed, 1e3 * u_ref, h.where[0], h.where[1], h.where[2]);
        // time.cfl does nothing for a fixed step.
        log.warn("the last good checkpoint (if any) is kept in %s/checkpoint; try a smaller %s\n", dir.c_str(),
                 cfg.dt_fixed > 0 ? "time.dt (or remove it for an adaptive step)" : "time.cfl");
        status = 4;
        stop_reason = "blow-up";
        break;
      }
    }
    if (sim.statistics) sample_statistics(sim, eps_t);
    if (sim.st.time >= prog.next_output - eps_t) {
      diagnostics_row();
      while (prog.next_output <= sim.st.time + eps_t) prog.next_output += cfg.output_interval;
    }
    samples_due();
    if (cfg.snapshot_interval > 0 && sim.st.time >= prog.next_snapshot - eps_t) {
      snapshot();
      while (prog.next_snapshot <= sim.st.time + eps_t) prog.next_snapshot += cfg.snapshot_interval;
    }
    if (checkpoint_due) {
      write_checkpoint(sim, prog, dir);
      while (prog.next_checkpoint <= sim.st.time + eps_t) prog.next_checkpoint += cfg.checkpoint_interval;
    }
    int sig = g_signal, any = 0;
    MPI_Allreduce(&sig, &any, 1, MPI_INT, MPI_MAX, comm);
    if (any) {
      write_checkpoint(sim, prog, dir);
      log.info("\nsignal %d: checkpoint written at t = %.6g s (step %ld); continue with\n  %s\n", any, sim.st.time,
               sim.st.step, restart_command(opt, program, sim.decomp.size, dir).c_str());
      status = 128 + any;
      stop_reason = "interrupted";
      break;
    }
    if (progress_timer.seconds() > 2.0) {
      progress_timer.reset();
      const double rate = (sim.st.step - step0) / wall.seconds();
      const double eta = (cfg.t_end - sim.st.time) / std::max(sim.st.dt, 1e-300) / std::max(rate, 1e-300);
      if (!fluid)
        log.info("t = %9.5f s / %g s  DEM step %8ld  %7.0f steps/s  ETA %s\n", sim.st.time, cfg.t_end, sim.st.step,
                 rate, hms(eta).c_str());
      else
        log.info("t = %9.4f s / %g s  dt = %.3e s  step %7ld  %7.1f steps/s  %.2f Mcell-steps/s  ETA %s\n", sim.st.time,
               cfg.t_end, sim.st.dt, sim.st.step, rate, rate * g.cells() / 1e6, hms(eta).c_str());
    }
  }
  // Stopped by time.max_steps short of time.end: not "finished" (a restart can go on).
  if (status == 0 && sim.st.time < cfg.t_end - std::max(eps_t, fluid ? 1e-6 * dt_prev : 0.0)) stop_reason = "stopped_max_steps";
  const double wall_s = wall.seconds();
  const double cpu_s = double(std::clock() - cpu0) / CLOCKS_PER_SEC;  // this rank's CPU time in the loop
  const long steps = sim.st.step - step0;

  if (status == 0) {
    // Checkpoint first: it then holds exactly what an uninterrupted run has at this step, so a
    // restart continues bit for bit (the final row and snapshot below are extras of this stop).
    write_checkpoint(sim, prog, dir);
    if (last_row_time < sim.st.time) diagnostics_row();
    // Not twice at one step: the loop has written one when time.end is a multiple of the interval.
    if (snapshot_step != sim.st.step) snapshot();
    sample("final");
  }

  // ---- summary
  JsonObject js;
  js.add("case", case_name(opt.original_case.empty() ? opt.case_path : opt.original_case));
  js.add("version", std::string(TURBID_VERSION));
  js.add("git_revision", std::string(TURBID_GIT_REVISION));
  js.add("command_line", command_line);
  js.add("start_time", std::string(start_utc));
  js.add("status", stop_reason);
  js.add("time", sim.st.time);
  js.add("steps", double(sim.st.step));
  js.add("wall_seconds", wall_s);
  js.add("cpu_seconds_rank0", cpu_s);
  js.add("ranks", double(sim.decomp.size));
  js.add_raw("fluid_solved", fluid ? "true" : "false");
  if (fluid) {
    js.add("cells", g.cells());
    js.add("cell_steps_per_second", steps > 0 ? steps * g.cells() / wall_s : 0.0);
    js.add("max_divergence", max_divergence(sim));
  }
  if (fluid) {
    // Where the time of a step went (rank 0's wall time per phase, summed over this run).
    std::ostringstream ph;
    ph << "{";
    for (std::size_t p = 0; p < kPhaseNames.size(); ++p)
      ph << (p ? ", " : "") << json_string(kPhaseNames[p]) << ": " << json_number(sim.phase_times.seconds[p], 6);
    ph << "}";
    js.add_raw("step_phase_seconds", ph.str());
  }
  if (front_s >= 0) {
    const double x0 = cfg.front_origin, run = cfg.lx - x0;
    const double speed = fit_front_speed(prog.front_t, prog.front_x, x0 + 0.1 * run, x0 + 0.8 * run);
    const double gprime = cfg.gravity * cfg.scalars[front_s].excess_density_ratio * ref[front_s];
    js.add("front_position", front);
    js.add("front_speed", speed);
    js.add("front_froude", speed / std::sqrt(gprime * cfg.ly));
    js.add("reduced_gravity", gprime);
    js.add("front_fit_window", "[" + std::to_string(x0 + 0.1 * run) + ", " + std::to_string(x0 + 0.8 * run) + "] m");
  }
  if (sim.statistics) js.add_raw("statistics", statistics_summary_json(*sim.statistics));
  double worst = 0.0;
  std::ostringstream budgets;
  budgets << "{";
  for (size_t s = 0; s < cfg.scalars.size(); ++s) {
    const auto b = global_budget(int(s));
    const SedimentBudget bu{initial_inventory[s], b[0], b[1], b[2], b[3], b[4], scalar_inventory(sim, int(s))};
    const double rel = bu.relative_error();
    worst = std::max(worst, rel);
    const ScalarConfig& sc = cfg.scalars[s];
    auto num = [](double v, int digits = 12) { return json_number(v, digits); };
    budgets << (s ? ", " : "") << json_string(sc.name) << ": {\"diameter\": " << num(sc.diameter, 6)
            << ", \"settling_velocity\": " << num(sc.settling_velocity, 6)
            << ", \"excess_density_ratio\": " << num(sc.excess_density_ratio, 6) << ", \"initial\": " << num(bu.initial)
            << ", \"inflow\": " << num(bu.inflow) << ", \"outflow\": " << num(bu.outflow)
            << ", \"deposited\": " << num(bu.deposited) << ", \"eroded\": " << num(bu.eroded)
            << ", \"bed\": " << num(bu.bed) << ", \"suspended\": " << num(bu.suspended)
            << ", \"relative_error\": " << num(rel, 4) << "}";
  }
  budgets << "}";
  if (!cfg.scalars.empty()) {
    js.add_raw("scalar_budget", budgets.str());
    js.add("sediment_budget_relative_error", worst);
  }
  double particle_rate = 0.0;  // particle-steps per wall second, all ranks
  if (dem) {
    const DemTotals t = dem->totals();
    const DemMemory mem = dem->memory();
    particle_rate = wall_s > 0 ? global_sum(sim.decomp, particle_steps) / wall_s : 0.0;
    const DemCase& pc = particle_case->dem;
    std::ostringstream pj;
    pj << "{\"coupling\": " << json_string(particle_case->coupling) << ", \"particles\": " << t.particles
       << ", \"injected\": " << t.injected << ", \"unplaced\": " << t.unplaced << ", \"removed\": " << t.removed
       << ", \"removed_mass\": " << json_number(t.removed_mass, 12) << ", \"removed_by_face\": {";
    for (int f = 0; f < kFaces; ++f) pj << (f ? ", " : "") << json_string(face_name(f)) << ": " << t.removed_by_face[size_t(f)];
    pj << "}, \"kinetic_energy\": " << json_number(t.kinetic_energy, 12) << ", \"contacts\": " << t.contacts
       << ", \"wall_contacts\": " << t.wall_contacts << ", \"max_overlap_ratio\": " << json_number(t.max_overlap_ratio, 6)
       << ", \"rotational_energy\": " << json_number(t.rotational_energy, 12)
       << ", \"potential_energy\": " << json_number(t.potential_energy, 12)
       << ", \"dem_dt\": " << json_number(dem->settings().dt, 6) << ", \"dt_rayleigh\": " << json_number(pc.dt_rayleigh, 6)
       << ", \"dt_contact\": " << json_number(pc.dt_hertz, 6) << ", \"dem_steps\": " << dem->steps()
       << ", \"neighbour_rebuilds\": " << t.rebuilds
       << ", \"volume_filtered\": " << (particle_case->volume_filtered ? "true" : "false")
       << ", \"fluid_fraction_floor_cells\": " << sim.particles->floored_cells
       << ", \"particle_steps_per_second\": " << json_number(particle_rate, 6)
       << ", \"bytes_per_particle_storage\": " << json_number(mem.storage, 6)
       << ", \"bytes_per_particle_lists\": " << json_number(mem.lists, 6)
       << ", \"bytes_per_particle_history\": " << json_number(mem.history, 6) << "}";
    js.add_raw("particles", pj.str());
    if (n_bins > 0) {  // the particle budget per size bin
      const ParticleBinBudget pb = particle_bin_budget(*dem, cfg.particle_bed_speed);
      std::ostringstream bj;
      bj << "{";
      for (size_t b = 0; b < n_bins; ++b)
        bj << (b ? ", " : "") << json_string(particle_bin_name(cfg.particle_bins, b))
           << ": {\"d_min\": " << json_number(cfg.particle_bins[b], 6) << ", \"d_max\": " << json_number(cfg.particle_bins[b + 1], 6)
           << ", \"injected\": " << json_number(pb.injected[b], 12) << ", \"suspended\": " << json_number(pb.suspended[b], 12)
           << ", \"bed\": " << json_number(pb.bed[b], 12) << ", \"removed\": " << json_number(pb.removed[b], 12) << "}";
      bj << "}";
      js.add_raw("particle_budget", bj.str());
      js.add("particle_budget_relative_error", pb.relative_error());
      // The whole sediment in kg, the grain classes (volume x grain density) and the particles
      // together: initial + inflow = suspended + bed + out, each phase to round-off.
      double m[8] = {0, 0, 0, 0, 0, 0, 0, 0};  // initial, inflow, classes: suspended, bed, out; particles: suspended, bed, out
      bool grains = false;
      for (size_t s = 0; s < cfg.scalars.size(); ++s) {
        const ScalarConfig& sc = cfg.scalars[s];
        if (!(sc.diameter > 0)) continue;
        grains = true;
        const auto b = global_budget(int(s));
        const double rho = sc.grain_density;
        m[0] += rho * initial_inventory[s];
        m[1] += rho * b[0];
        m[2] += rho * scalar_inventory(sim, int(s));
        m[3] += rho * b[4];
        m[4] += rho * b[1];
      }
      for (size_t b = 0; b < n_bins; ++b) {
        m[1] += pb.injected[b];
        m[5] += pb.suspended[b];
        m[6] += pb.bed[b];
        m[7] += pb.removed[b];
      }
      if (grains) {
        const double in = m[0] + m[1], err = std::abs(in - m[2] - m[3] - m[4] - m[5] - m[6] - m[7]) / in;
        std::ostringstream mj;
        mj << "{\"initial\": " << json_number(m[0], 12) << ", \"inflow\": " << json_number(m[1], 12)
           << ", \"classes_suspended\": " << json_number(m[2], 12) << ", \"classes_bed\": " << json_number(m[3], 12)
           << ", \"classes_outflow\": " << json_number(m[4], 12) << ", \"particles_suspended\": " << json_number(m[5], 12)
           << ", \"particles_bed\": " << json_number(m[6], 12) << ", \"particles_removed\": " << json_number(m[7], 12)
           << ", \"relative_error\": " << json_number(err, 4) << "}";
        js.add_raw("sediment_mass_budget", mj.str());
        log.info("sediment (classes and particles, kg): in %.6g = suspended %.6g + %.6g, bed %.6g + %.6g, out %.6g + %.6g; "
                 "closes to %.2g\n", in, m[2], m[5], m[3], m[6], m[4], m[7], err);
      }
    }
    if (t.removed > 0)
      log.info("particles: %ld left the domain through open faces (%.4g kg), counted in summary.json\n", t.removed,
               t.removed_mass);
    if (sim.particles->floored_cells > 0)
      log.warn("particles: the fluid fraction fell below its floor %.2g in up to %ld cell(s) in a step; the water's "
               "equations and the dense drag held it there (a packing denser than random, or particles larger than "
               "the cells)\n", kFluidFractionFloor, sim.particles->floored_cells);
    if (t.max_overlap_ratio > 0.05)
      log.warn("the largest particle overlap is %.1f %% of a radius (soft contacts: consider a stiffer material)\n",
               100 * t.max_overlap_ratio);
  }
  // Span-averaged side view of the front scalar for the plots.
  if (front_s >= 0) {
    const auto view = side_view(sim, front_s);
    on_every_rank(comm, [&] {
      if (rank != 0) return;
      std::ostringstream sv;
      sv << "# span-averaged " << cfg.front_scalar << " at t = " << sim.st.time << " s; rows: y cells (bottom first), "
         << "columns: x cells; x_centres then y_centres on the first two rows\n";
      for (int i = 0; i < g.nx; ++i) sv << (i ? "," : "") << g.x_centre(i);
      sv << "\n";
      for (int j = 0; j < g.ny; ++j) sv << (j ? "," : "") << g.yc[j];
      sv << "\n";
      for (int j = 0; j < g.ny; ++j) {
        for (int i = 0; i < g.nx; ++i) sv << (i ? "," : "") << view[std::size_t(j) * g.nx + i];
        sv << "\n";
      }
      write_file_atomic(dir + "/side_view.csv", sv.str());
    });
  }
  on_every_rank(comm, [&] {
    if (rank == 0) write_file_atomic(dir + "/summary.json", js.str());
  });
  const char* how = stop_reason == "stopped_max_steps" ? "stopped by time.max_steps" : stop_reason.c_str();
  if (fluid)
    log.info("%s at t = %.6g s after %ld steps in %.1f s (%.2f M cell-steps/s)\n", how, sim.st.time, steps, wall_s,
             steps > 0 ? steps * g.cells() / wall_s / 1e6 : 0.0);
  else
    log.info("%s at t = %.6g s after %ld DEM steps in %.1f s (%.3g M particle-steps/s)\n", how, sim.st.time, steps,
             wall_s, particle_rate / 1e6);
  if (front_s >= 0) log.info("front position %.4f m\n", front);
  if (rank == 0 && status == 0 && cfg.plots && fluid) {  // tools/plot_run.py plots the fluid and the scalars
    const std::string cmd = "/usr/bin/python3 " + std::string(TURBID_SOURCE_DIR) + "/tools/plot_run.py '" + dir + "'";
    if (std::system(cmd.c_str()) != 0) log.warn("plotting failed (%s); the data files are complete\n", cmd.c_str());
  }
  log.info("results: %s/summary.json, timeseries.csv, %s (ParaView)\n", dir.c_str(),
           !fluid ? "particles.pvd" : dem ? "fields.pvd, particles.pvd" : "fields.pvd");
  return status;
}

}  // namespace turbid
