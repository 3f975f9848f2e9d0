#include "io/checkpoint.hpp"

#include <fftw3.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <type_traits>

#include "core/binary_io.hpp"
#include "diagnostics/statistics.hpp"
#include "io/collective.hpp"

namespace fs = std::filesystem;

namespace turbid {

namespace {

// 02: deposits, erosion; 03: the process grid px x pz (a field's slab on a rank depends on it,
// and two grids can give slabs of one length: 2 x 1 and 1 x 2 on an nx = nz grid); 04: each
// scalar's initial inventory, appended (the sediment budget of a continued run then counts from
// the original start, not from the restart); 05: the particle snapshots' index, appended, and
// with a [particles] section the particles in particles_NNNN.bin beside each rank file (and with
// particles.fluid_acceleration the water's last cell-centre velocity in kinematics_NNNN.bin).
constexpr char kMagic[8] = {'T', 'U', 'R', 'B', 'C', 'K', '0', '5'};
constexpr char kMagic04[8] = {'T', 'U', 'R', 'B', 'C', 'K', '0', '4'};
constexpr char kMagic03[8] = {'T', 'U', 'R', 'B', 'C', 'K', '0', '3'};
constexpr char kMagic02[8] = {'T', 'U', 'R', 'B', 'C', 'K', '0', '2'};

std::string wisdom_file(const std::string& dir, int rank) {
  char b[40];
  std::snprintf(b, sizeof b, "/fftw_wisdom_%04d.txt", rank);
  return dir + b;
}

std::string rank_file(const std::string& dir, int rank) {
  char b[32];
  std::snprintf(b, sizeof b, "/rank_%04d.bin", rank);
  return dir + b;
}

std::string particle_file(const std::string& dir, int rank) {
  char b[40];
  std::snprintf(b, sizeof b, "/particles_%04d.bin", rank);
  return dir + b;
}

// fluid_acceleration: the water's cell-centre velocity of the step before, per rank.
std::string kinematics_file(const std::string& dir, int rank) {
  char b[40];
  std::snprintf(b, sizeof b, "/kinematics_%04d.bin", rank);
  return dir + b;
}

// The water's cell-centre velocity of the last step and its time (FluidKinematics::previous:
// the time part of Du/Dt in the next step), with this rank's block.
void write_kinematics(const FluidKinematics& k, const Decomp& d, const std::string& path) {
  write_binary_durable(path, [&](std::ostream& file) {
    BinaryWriter w{file};
    for (const int v : {d.size, d.i0, d.k0, d.nxl, d.nzl, k.has_previous ? 1 : 0}) w.put(std::int32_t(v));
    w.put(k.previous_time);
    for (const Field& f : k.previous) w.put_vec(f.a);
  });
}

// Takes it back where the file was written for this very block (the same ranks and process
// grid); elsewhere, or without the file, the first step after the restart has no time part.
void read_kinematics(FluidKinematics& k, const Decomp& d, const std::string& path) {
  k.has_previous = false;
  if (!fs::exists(path)) return;
  BinaryReader r{std::ifstream(path, std::ios::binary), path};
  int head[6];
  for (int& v : head) v = r.get<std::int32_t>();
  if (head[0] != d.size || head[1] != d.i0 || head[2] != d.k0 || head[3] != d.nxl || head[4] != d.nzl) return;
  const double t = r.get<double>();
  for (Field& f : k.previous) {
    const std::vector<double> v = r.get_vec();
    if (v.size() != f.a.size()) throw CorruptFile(path + " is corrupt: a velocity field of another size");
    std::copy(v.begin(), v.end(), f.a.begin());
  }
  k.previous_time = t;
  k.has_previous = head[5] != 0;
}

// The particle files of a checkpoint: particles_0000.bin on, as many as there are.
std::vector<std::string> particle_files(const std::string& dir) {
  std::vector<std::string> files;
  while (fs::exists(particle_file(dir, int(files.size())))) files.push_back(particle_file(dir, int(files.size())));
  return files;
}

// The fields a checkpoint holds, in order (const or mutable, after the simulation's constness).
template <class Sim>
auto fields_of(Sim& sim) {
  using F = std::conditional_t<std::is_const_v<Sim>, const Field, Field>;
  std::vector<F*> f{&sim.st.u, &sim.st.v, &sim.st.w, &sim.st.p, &sim.st.nu_t};
  for (F& c : sim.st.c) f.push_back(&c);
  return f;
}

// The marker a checkpoint folder gets last, once every file in it is on disk: a folder without it
// is incomplete (a crash while it was written or removed) and is never read.
constexpr const char* kComplete = "/complete";
bool complete(const std::string& dir) { return fs::exists(dir + kComplete); }

// Fault injection for the tests of the rotation (tests/cli/checkpoint_faults.sh): with
// TURBID_CRASH_IN_CHECKPOINT=N the process kills itself (SIGKILL, as a power cut would stop it)
// at point N of write_checkpoint. Unset, nothing happens.
void crash_point(int n) {
  const char* e = std::getenv("TURBID_CRASH_IN_CHECKPOINT");
  if (e && std::atoi(e) == n) std::raise(SIGKILL);
}

// The folder a restart reads: RUN/checkpoint when complete, else RUN/checkpoint.old when complete
// (a crash between the two renames of the rotation), else (checkpoints written before the marker
// existed) whichever of the two holds a rank file.
std::string readable_checkpoint(const std::string& checkpoint_dir) {
  const std::string old = checkpoint_dir + ".old";
  if (complete(checkpoint_dir)) return checkpoint_dir;
  if (complete(old)) return old;
  if (!fs::exists(rank_file(checkpoint_dir, 0)) && fs::exists(rank_file(old, 0))) return old;
  return checkpoint_dir;
}

void write_rank_files(const Simulation& sim, const RunProgress& prog, const std::string& tmp) {
  const Decomp& d = sim.decomp;
  write_binary_durable(rank_file(tmp, d.rank), [&](std::ostream& file) {
    BinaryWriter w{file};
    file.write(kMagic, sizeof kMagic);
    w.put(std::int32_t(sim.grid.nx));
    w.put(std::int32_t(sim.grid.ny));
    w.put(std::int32_t(sim.grid.nz));
    w.put(std::int32_t(d.size));
    w.put(std::int32_t(d.rank));
    w.put(std::int32_t(d.px));
    w.put(std::int32_t(d.pz));
    w.put(std::int32_t(sim.st.c.size()));
    w.put(sim.st.time);
    w.put(sim.st.dt);
    w.put(std::int64_t(sim.st.step));
    for (const ScalarBudget& b : sim.st.budget) {
      w.put(b.inflow);
      w.put(b.outflow);
      w.put(b.deposited);
      w.put(b.eroded);
    }
    for (const auto& dep : sim.st.deposit) w.put_vec(dep);
    w.put(std::uint64_t(sim.st.outflow_velocity.size()));
    for (const auto& v : sim.st.outflow_velocity) w.put_vec(v);
    for (const Field* f : fields_of(sim)) w.put_vec(f->a);
    w.put(prog.next_output);
    w.put(prog.next_snapshot);
    w.put(prog.next_checkpoint);
    w.put(std::int32_t(prog.snapshots_written));
    w.put(std::int32_t(prog.samples_done));
    w.put_vec(prog.front_t);
    w.put_vec(prog.front_x);
    w.put(std::uint64_t(prog.snapshot_files.size()));
    for (const auto& [t, name] : prog.snapshot_files) {
      w.put(t);
      w.put_str(name);
    }
    w.put_vec(prog.initial_inventory);
    w.put(std::uint64_t(prog.particle_snapshot_files.size()));
    for (const auto& [t, name] : prog.particle_snapshot_files) {
      w.put(t);
      w.put_str(name);
    }
  });
  if (sim.particles) {
    write_binary_durable(particle_file(tmp, d.rank), [&](std::ostream& pf) { sim.particles->dem->write_state(pf); });
    if (sim.particles->kinematics.acceleration_on)
      write_kinematics(sim.particles->kinematics, d, kinematics_file(tmp, d.rank));
  }
  if (sim.statistics) write_statistics_state(sim, tmp);
  // The FFT plans of this run (FFTW_MEASURE picks them by timing): a restart imports them so
  // that it executes exactly the same arithmetic, which bit-identity needs.
  const std::string wisdom = wisdom_file(tmp, d.rank);
  if (!fftw_export_wisdom_to_filename(wisdom.c_str())) throw std::runtime_error(os_error("cannot write " + wisdom));
  sync_file(wisdom);
  if (d.rank == 0 && !prog.resolved_config.empty()) {
    write_file_durable(tmp + "/case.toml", prog.resolved_config);
    write_file_durable(tmp + "/origin.txt", prog.origin);
  }
}

}  // namespace

void write_checkpoint(const Simulation& sim, const RunProgress& prog, const std::string& run_dir) {
  const Decomp& d = sim.decomp;
  const std::string tmp = run_dir + "/checkpoint.tmp", final_dir = run_dir + "/checkpoint",
                    old = run_dir + "/checkpoint.old";
  on_every_rank(d.comm, [&] {
    if (d.rank != 0) return;
    fs::remove_all(tmp);
    fs::create_directories(tmp);
  });
  try {
    on_every_rank(d.comm, [&] { write_rank_files(sim, prog, tmp); });
  } catch (const std::exception&) {
    // The previous checkpoint is untouched; the partial one goes (it may be what filled the disk).
    std::error_code ec;
    if (d.rank == 0) fs::remove_all(tmp, ec);
    throw;
  }
  crash_point(0);
  // Rotation, safe against a crash at any point: there is always a complete RUN/checkpoint or a
  // complete RUN/checkpoint.old, and readable_checkpoint finds it; every step reaches the disk
  // (fsync of the folder) before the next.
  on_every_rank(d.comm, [&] {
    if (d.rank != 0) return;
    write_file_durable(tmp + kComplete, std::to_string(d.size) + " rank(s)\n");
    sync_folder(tmp);
    crash_point(1);
    const bool current_good = complete(final_dir) || (fs::exists(rank_file(final_dir, 0)) && !complete(old));
    if (current_good) {
      // The current checkpoint becomes .old (an older .old, now superseded, goes first).
      fs::remove_all(old);
      fs::rename(final_dir, old);
    } else {
      // No good RUN/checkpoint (a crash left the good one as .old): keep .old, clear the rest.
      fs::remove_all(final_dir);
    }
    sync_folder(run_dir);
    crash_point(2);
    fs::rename(tmp, final_dir);
    sync_folder(run_dir);
    crash_point(3);
    // .old loses its marker first, so a crash inside remove_all leaves a folder never read.
    if (fs::exists(old + kComplete)) {
      fs::remove(old + kComplete);
      sync_folder(old);
    }
    crash_point(4);
    fs::remove_all(old);
    sync_folder(run_dir);
  });
}

namespace {

// One rank's file, whole.
struct RankFile {
  int nx = 0, ny = 0, nz = 0, size = 0, rank = 0, px = 0, pz = 0, ns = 0;
  bool v02 = false, v03 = false, v04 = false;
  double time = 0, dt = 0;
  long step = 0;
  std::vector<ScalarBudget> budget;
  std::vector<std::vector<double>> deposit, outflow, fields;
  RunProgress prog;
};

// Reads the header only (header_only) or the whole file; n_fields: the fields the case has.
RankFile read_rank_file(const std::string& path, const Grid& g, std::size_t n_fields, bool header_only) {
  BinaryReader r{std::ifstream(path, std::ios::binary), path};
  RankFile h;
  if (!r.f) throw std::runtime_error(os_error("cannot read checkpoint file " + path));
  char magic[8];
  r.f.read(magic, sizeof magic);
  h.v02 = r.f && std::equal(magic, magic + 8, kMagic02);
  h.v03 = r.f && std::equal(magic, magic + 8, kMagic03);
  h.v04 = r.f && std::equal(magic, magic + 8, kMagic04);
  if (!r.f || !(h.v02 || h.v03 || h.v04 || std::equal(magic, magic + 8, kMagic)))
    throw CorruptFile(path + " is not a turbid checkpoint");
  h.nx = r.get<std::int32_t>(), h.ny = r.get<std::int32_t>(), h.nz = r.get<std::int32_t>();
  h.size = r.get<std::int32_t>(), h.rank = r.get<std::int32_t>();
  // Format 02 did not record its process grid: it was then most likely the automatic x-first one.
  if (h.v02) x_first_process_grid(g, h.size, h.px, h.pz);
  else {
    h.px = r.get<std::int32_t>();
    h.pz = r.get<std::int32_t>();
  }
  h.ns = r.get<std::int32_t>();
  // Counts read back as they were written, or the file is damaged (a negative count would be
  // an allocation of 2^64 values).
  if (h.size < 1 || h.rank < 0 || h.rank >= h.size || h.px < 1 || h.pz < 1 || h.px * h.pz != h.size || h.ns < 0 ||
      h.ns > 1 << 20)
    throw CorruptFile(path + " is corrupt: its header reads " + std::to_string(h.size) + " ranks, rank " +
                             std::to_string(h.rank) + ", process grid " + std::to_string(h.px) + " x " +
                             std::to_string(h.pz) + ", " + std::to_string(h.ns) + " scalars");
  if (h.nx != g.nx || h.ny != g.ny || h.nz != g.nz)
    throw std::runtime_error("checkpoint grid " + std::to_string(h.nx) + "x" + std::to_string(h.ny) + "x" +
                             std::to_string(h.nz) + " differs from the case grid");
  if (header_only) return h;
  if (std::size_t(h.ns) + 5 != n_fields)
    throw std::runtime_error(path + " holds " + std::to_string(h.ns) + " scalars, the case " + std::to_string(n_fields - 5));
  h.time = r.get<double>();
  h.dt = r.get<double>();
  h.step = long(r.get<std::int64_t>());
  h.budget.resize(std::size_t(h.ns));
  for (ScalarBudget& b : h.budget) {
    b.inflow = r.get<double>();
    b.outflow = r.get<double>();
    b.deposited = r.get<double>();
    b.eroded = r.get<double>();
  }
  h.deposit.resize(std::size_t(h.ns));
  for (auto& dep : h.deposit) dep = r.get_vec();
  h.outflow.resize(r.get<std::uint64_t>());
  for (auto& v : h.outflow) v = r.get_vec();
  h.fields.resize(n_fields);
  for (auto& f : h.fields) f = r.get_vec();
  RunProgress& prog = h.prog;
  prog.next_output = r.get<double>();
  prog.next_snapshot = r.get<double>();
  prog.next_checkpoint = r.get<double>();
  prog.snapshots_written = r.get<std::int32_t>();
  prog.samples_done = r.get<std::int32_t>();
  prog.front_t = r.get_vec();
  prog.front_x = r.get_vec();
  const auto nsnap = r.get<std::uint64_t>();
  for (std::uint64_t q = 0; q < nsnap; ++q) {
    const double t = r.get<double>();
    prog.snapshot_files.emplace_back(t, r.get_str());
  }
  if (!h.v02 && !h.v03) prog.initial_inventory = r.get_vec();
  if (!h.v02 && !h.v03 && !h.v04) {
    const auto npsnap = r.get<std::uint64_t>();
    for (std::uint64_t q = 0; q < npsnap; ++q) {
      const double t = r.get<double>();
      prog.particle_snapshot_files.emplace_back(t, r.get_str());
    }
  }
  return h;
}

// Where a cell of this rank's block (ghosts included) lies in the blocks of another process
// grid, along one axis: the block and the index in it. Across a periodic face the image's block;
// beyond a wall the ghost of the block at that wall.
struct AxisSource {
  std::vector<int> block, index;  // per local index + ng
};
AxisSource axis_source(int first, int local, int ng, int n, int parts, bool periodic) {
  std::vector<int> start, count;
  split_evenly(n, parts, start, count);
  AxisSource a;
  for (int i = -ng; i < local + ng; ++i) {
    int q = first + i;
    if (periodic) q = ((q % n) + n) % n;
    int b = int(std::upper_bound(start.begin(), start.end(), q) - start.begin()) - 1;
    b = std::clamp(b, 0, parts - 1);
    a.block.push_back(b);
    a.index.push_back(q - start[std::size_t(b)]);
  }
  return a;
}

}  // namespace

void read_checkpoint(Simulation& sim, RunProgress& prog, const std::string& checkpoint_dir) {
  const Decomp& d = sim.decomp;
  const Grid& g = sim.grid;
  const std::string dir = readable_checkpoint(checkpoint_dir);
  auto fields = fields_of(sim);
  const RankFile head = read_rank_file(rank_file(dir, 0), g, fields.size(), true);
  if (head.ns != int(sim.st.c.size())) throw std::runtime_error("checkpoint has a different number of scalars");
  const bool same_layout = head.size == d.size && head.px == d.px && head.pz == d.pz;
  if (same_layout) {
    // This rank's own file: its state exactly, ghosts included (bit-identical continuation).
    RankFile h = read_rank_file(rank_file(dir, d.rank), g, fields.size(), false);
    sim.st.time = h.time;
    sim.st.dt = h.dt;
    sim.st.step = h.step;
    sim.st.budget = h.budget;
    for (std::size_t s = 0; s < sim.st.deposit.size(); ++s) {
      if (h.deposit[s].size() != sim.st.deposit[s].size()) throw std::runtime_error("checkpoint deposit map size mismatch");
      sim.st.deposit[s] = std::move(h.deposit[s]);
    }
    sim.st.outflow_velocity = std::move(h.outflow);
    for (std::size_t q = 0; q < fields.size(); ++q) {
      if (h.fields[q].size() != fields[q]->a.size()) throw std::runtime_error("checkpoint field size mismatch");
      std::copy(h.fields[q].begin(), h.fields[q].end(), fields[q]->a.begin());
    }
    prog = std::move(h.prog);
  } else {
    // Another process grid: every cell of this block, ghosts included, from the block of the
    // writing run that holds it (its interior, the image across a periodic face, or the ghost
    // beyond a wall), so the state is the one written, laid out anew; the sums of the budgets
    // go to rank 0. Each rank reads the files whose blocks overlap its own.
    const int ng = g.ng;
    const AxisSource sx = axis_source(d.i0, d.nxl, ng, g.nx, head.px, d.periodic_x);
    const AxisSource sz = axis_source(d.k0, d.nzl, ng, g.nz, head.pz, d.periodic_z);
    std::vector<int> wx, wnx, wz, wnz;
    split_evenly(g.nx, head.px, wx, wnx);
    split_evenly(g.nz, head.pz, wz, wnz);
    for (ScalarBudget& b : sim.st.budget) b = ScalarBudget{};
    bool progress_read = false;
    for (int cx = 0; cx < head.px; ++cx)
      for (int cz = 0; cz < head.pz; ++cz) {
        const int writer = cx * head.pz + cz;
        const bool overlaps = std::count(sx.block.begin(), sx.block.end(), cx) > 0 &&
                              std::count(sz.block.begin(), sz.block.end(), cz) > 0;
        // Every rank reads rank 0's file (the run's progress), rank 0 every file (the budgets).
        if (!overlaps && writer != 0 && d.rank != 0) continue;
        RankFile h = read_rank_file(rank_file(dir, writer), g, fields.size(), false);
        if (h.size != head.size || h.px != head.px || h.pz != head.pz)
          throw std::runtime_error(rank_file(dir, writer) + " belongs to another checkpoint");
        if (!progress_read) {
          sim.st.time = h.time;
          sim.st.dt = h.dt;
          sim.st.step = h.step;
          progress_read = true;
        }
        if (writer == 0) prog = h.prog;  // the snapshot index lives with rank 0
        if (d.rank == 0)
          for (std::size_t s = 0; s < h.budget.size(); ++s) {
            sim.st.budget[s].inflow += h.budget[s].inflow;
            sim.st.budget[s].outflow += h.budget[s].outflow;
            sim.st.budget[s].deposited += h.budget[s].deposited;
            sim.st.budget[s].eroded += h.budget[s].eroded;
          }
        if (!overlaps) continue;
        const int wnxl = wnx[std::size_t(cx)], wnzl = wnz[std::size_t(cz)];
        // The writer's field layout (core/field.hpp).
        const std::size_t sy = std::size_t(wnxl + 2 * ng), sxy = sy * std::size_t(g.ny + 2 * ng);
        auto at = [&](int i, int j, int k) { return std::size_t(i + ng) + sy * std::size_t(j + ng) + sxy * std::size_t(k + ng); };
        for (std::size_t q = 0; q < fields.size(); ++q) {
          if (h.fields[q].size() != sxy * std::size_t(wnzl + 2 * ng)) throw std::runtime_error("checkpoint field size mismatch");
          Field& f = *fields[q];
          for (int k = -ng; k < d.nzl + ng; ++k) {
            if (sz.block[std::size_t(k + ng)] != cz) continue;
            const int kw = sz.index[std::size_t(k + ng)];
            for (int j = -ng; j < g.ny + ng; ++j)
              for (int i = -ng; i < d.nxl + ng; ++i)
                if (sx.block[std::size_t(i + ng)] == cx)
                  f(i, j, k) = h.fields[q][at(sx.index[std::size_t(i + ng)], j, kw)];
          }
        }
        for (std::size_t s = 0; s < sim.st.deposit.size(); ++s) {
          if (sim.st.deposit[s].empty()) continue;
          if (h.deposit[s].size() != std::size_t(wnxl) * wnzl) throw std::runtime_error("checkpoint deposit map size mismatch");
          for (int k = 0; k < d.nzl; ++k)
            for (int i = 0; i < d.nxl; ++i)
              if (sx.block[std::size_t(i + ng)] == cx && sz.block[std::size_t(k + ng)] == cz)
                sim.st.deposit[s][std::size_t(i) + std::size_t(d.nxl) * k] =
                    h.deposit[s][std::size_t(sx.index[std::size_t(i + ng)]) + std::size_t(wnxl) * sz.index[std::size_t(k + ng)]];
        }
        // Outflow faces: x faces hold (j, k) cells, y faces (i, k), z faces (i, j).
        for (int f = 0; f < kFaces && f < int(h.outflow.size()); ++f) {
          std::vector<double>& mine = sim.st.outflow_velocity[std::size_t(f)];
          const std::vector<double>& theirs = h.outflow[std::size_t(f)];
          if (mine.empty() || theirs.empty()) continue;
          const int axis = f / 2;
          for (int t2 = 0; t2 < (axis == 2 ? g.ny : d.nzl); ++t2)
            for (int t1 = 0; t1 < (axis == 0 ? g.ny : d.nxl); ++t1) {
              const bool in_x = axis == 0 || sx.block[std::size_t(t1 + ng)] == cx;
              const bool in_z = axis == 2 || sz.block[std::size_t(t2 + ng)] == cz;
              if (!in_x || !in_z) continue;
              const std::size_t src = axis == 0 ? std::size_t(t1) + std::size_t(g.ny) * sz.index[std::size_t(t2 + ng)]
                                      : axis == 1 ? std::size_t(sx.index[std::size_t(t1 + ng)]) + std::size_t(wnxl) * sz.index[std::size_t(t2 + ng)]
                                                  : std::size_t(sx.index[std::size_t(t1 + ng)]) + std::size_t(wnxl) * t2;
              mine[std::size_t(t1) + std::size_t(axis == 0 ? g.ny : d.nxl) * t2] = theirs.at(src);
            }
        }
      }
  }
  if (!prog.initial_inventory.empty() && prog.initial_inventory.size() != sim.st.c.size())
    throw std::runtime_error("checkpoint initial inventories do not match the scalars");
  const std::vector<std::string> pfiles = particle_files(dir);
  if (sim.particles && pfiles.empty())
    throw std::runtime_error("the checkpoint holds no particles, and the case has a [particles] section");
  if (!sim.particles && !pfiles.empty())
    throw std::runtime_error("the checkpoint holds particles, and the case has no [particles] section");
  if (sim.particles) sim.particles->dem->read_state(pfiles);
  if (sim.particles && sim.particles->kinematics.acceleration_on)
    read_kinematics(sim.particles->kinematics, d, kinematics_file(dir, d.rank));
  if (sim.statistics) read_statistics_state(sim, dir);
}

std::string checkpoint_case_file(const std::string& checkpoint_dir) {
  const std::string dir = readable_checkpoint(checkpoint_dir);
  return fs::exists(dir + "/case.toml") ? dir + "/case.toml" : "";
}

std::string checkpoint_origin(const std::string& checkpoint_dir, const std::string& key) {
  const std::string file = checkpoint_case_file(checkpoint_dir);
  if (file.empty()) return "";
  std::ifstream in(fs::path(file).parent_path() / "origin.txt");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key + "=", 0) == 0) return line.substr(key.size() + 1);
  return "";
}

bool import_fft_plans(const std::string& checkpoint_dir, int rank) {
  const std::string dir = readable_checkpoint(checkpoint_dir);
  return fftw_import_wisdom_from_filename(wisdom_file(dir, rank).c_str()) != 0;
}

}  // namespace turbid
