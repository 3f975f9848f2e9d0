// The DEM-only driver: read the case, inject, step to time.end, write the time series,
// particle snapshots and summary. Sequence per outer interval: advance to the next output time
// (DEM steps of dt), write what is due.
#include "particles/dem_run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/config_reader.hpp"
#include "core/log.hpp"
#include "core/timer.hpp"
#include "io/timeseries.hpp"
#include "particles/dem_config.hpp"
#include "particles/dem_output.hpp"

namespace turbid {

bool is_dem_case(const toml::table& doc) { return doc.contains("dem") && !doc.contains("flow"); }

void resolve_dem_case(toml::table& doc) { (void)read_dem_case(doc); }

int run_dem_case(toml::table& doc, const RunOptions& opt, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  Log log{rank, opt.quiet, nullptr};
  DemCase c = read_dem_case(doc);

  // Rank 0 creates the folder; its name (or an error) is broadcast.
  std::string dir, error;
  if (rank == 0) {
    try {
      dir = prepare_run_dir(opt);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  auto bcast = [&](std::string& s) {
    int n = static_cast<int>(s.size());
    MPI_Bcast(&n, 1, MPI_INT, 0, comm);
    s.resize(static_cast<size_t>(n));
    MPI_Bcast(s.data(), n, MPI_CHAR, 0, comm);
  };
  bcast(error);
  if (!error.empty()) throw ConfigError(error);
  bcast(dir);
  if (rank == 0) write_file_atomic(dir + "/config.resolved.toml", to_toml_string(doc));

  DemSystem dem(comm, c.settings);
  for (const auto& j : c.injectors) dem.add_injector(j);
  log.info("DEM case: box %.4g x %.4g x %.4g m, dt = %.3g s (recommended <= %.3g s), %d rank(s) (%d x %d)\n",
           c.settings.box_hi.x - c.settings.box_lo.x, c.settings.box_hi.y - c.settings.box_lo.y,
           c.settings.box_hi.z - c.settings.box_lo.z, c.settings.dt, c.dt_recommended, size, dem.partition().px,
           dem.partition().pz);

  TimeSeries series(dir + "/timeseries.csv",
                    {"time", "particles", "kinetic_energy", "rotational_energy", "potential_energy", "contacts",
                     "wall_contacts", "max_overlap_ratio", "injected", "removed"},
                    rank == 0);
  ParticleWriter writer(dir, comm);
  auto record = [&] {
    const DemTotals t = dem.totals();
    series.row({dem.time(), double(t.particles), t.kinetic_energy, t.rotational_energy, t.potential_energy,
                double(t.contacts), double(t.wall_contacts), t.max_overlap_ratio, double(t.injected),
                double(t.removed)});
    return t;
  };

  WallTimer wall, progress;
  const double dt = c.settings.dt;
  const long n_steps = std::lround(std::ceil(c.t_end / dt - 1e-9));
  const long series_every = std::max(1L, std::lround(c.series_interval / dt));
  const long snap_every = c.snapshot_interval > 0 ? std::max(1L, std::lround(c.snapshot_interval / dt)) : 0;
  dem.initialize();
  record();
  if (snap_every) writer.write(dem.particles(), dem.time());
  double particle_steps = 0;
  bool progress_shown = false;
  for (long n = 0; n < n_steps;) {
    // Run to the next row, snapshot or progress check in one go (fused kicks).
    long next = std::min(n_steps, (n / series_every + 1) * series_every);
    if (snap_every) next = std::min(next, (n / snap_every + 1) * snap_every);
    next = std::min(next, n + 200);
    const double before = static_cast<double>(dem.particles().n_local);
    dem.advance_steps(next - n, dt);
    particle_steps += 0.5 * (before + static_cast<double>(dem.particles().n_local)) * static_cast<double>(next - n);
    n = next;
    if (n % series_every == 0 || n == n_steps) record();
    if (snap_every && (n % snap_every == 0 || n == n_steps)) writer.write(dem.particles(), dem.time());
    if (progress.seconds() > c.progress_interval && rank == 0 && !opt.quiet) {
      const double rate = n / wall.seconds();
      std::printf("\rt = %.5f s of %.5g  step %ld/%ld  %.0f steps/s  ETA %.0f s   ", dem.time(), c.t_end, n, n_steps,
                  rate, (n_steps - n) / rate);
      std::fflush(stdout);
      progress.reset();
      progress_shown = true;
    }
  }
  const double seconds = wall.seconds();
  if (progress_shown) std::printf("\n");  // the progress line ends without a newline
  const DemTotals t = dem.totals();
  const DemMemory mem = dem.memory();
  if (size > 1) MPI_Allreduce(MPI_IN_PLACE, &particle_steps, 1, MPI_DOUBLE, MPI_SUM, comm);
  if (t.removed > 0) log.warn("%ld particle(s) left the domain and were removed\n", t.removed);
  if (t.max_overlap_ratio > 0.05)
    log.warn("largest overlap is %.1f %% of a radius (soft contacts: consider a stiffer material)\n",
             100 * t.max_overlap_ratio);
  if (rank == 0) {
    JsonObject j;
    j.add("kind", std::string("dem"));
    j.add("time", dem.time());
    j.add("steps", static_cast<double>(dem.steps()));
    j.add("dt", dt);
    j.add("dt_rayleigh", c.dt_rayleigh);
    j.add("dt_contact", c.dt_hertz);
    j.add("ranks", static_cast<double>(size));
    j.add("particles", static_cast<double>(t.particles));
    j.add("injected", static_cast<double>(t.injected));
    j.add("unplaced", static_cast<double>(t.unplaced));
    j.add("removed", static_cast<double>(t.removed));
    j.add("kinetic_energy", t.kinetic_energy);
    j.add("rotational_energy", t.rotational_energy);
    j.add("contacts", static_cast<double>(t.contacts));
    j.add("wall_contacts", static_cast<double>(t.wall_contacts));
    j.add("max_overlap_ratio", t.max_overlap_ratio);
    j.add("neighbour_rebuilds", static_cast<double>(t.rebuilds));
    j.add("wall_seconds", seconds);
    j.add("particle_steps_per_second", particle_steps / seconds);
    j.add("bytes_per_particle_storage", mem.storage);
    j.add("bytes_per_particle_lists", mem.lists);
    j.add("bytes_per_particle_history", mem.history);
    write_file_atomic(dir + "/summary.json", j.str());
    log.info("done: %ld particles, %ld contacts, %.3g particle-steps/s, %.1f s wall; output in %s\n", t.particles,
             t.contacts, particle_steps / seconds, seconds, dir.c_str());
  }
  return 0;
}

}  // namespace turbid
