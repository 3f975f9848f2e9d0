#include "io/checkpoint.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <type_traits>

#include "core/binary_io.hpp"

namespace fs = std::filesystem;

namespace turbid {

namespace {

// 02: deposits, erosion; 03: the process grid px x pz (a field's slab on a rank depends on it,
// and two grids can give slabs of one length: 2 x 1 and 1 x 2 on an nx = nz grid); 04: each
// scalar's initial inventory, appended (the sediment budget of a continued run then counts from
// the original start, not from the restart); 05: the particle snapshots' index, appended, and
// with a [particles] section the particles in particles_NNNN.bin beside each rank file.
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

}  // namespace

void write_checkpoint(const Simulation& sim, const RunProgress& prog, const std::string& run_dir) {
  const Decomp& d = sim.decomp;
  const std::string tmp = run_dir + "/checkpoint.tmp", final_dir = run_dir + "/checkpoint",
                    old = run_dir + "/checkpoint.old";
  if (d.rank == 0) {
    fs::remove_all(tmp);
    fs::create_directories(tmp);
  }
  MPI_Barrier(d.comm);
  {
    std::ofstream file(rank_file(tmp, d.rank), std::ios::binary);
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
    file.flush();
    if (!file) throw std::runtime_error("cannot write checkpoint " + rank_file(tmp, d.rank));
  }
  if (sim.particles) {
    std::ofstream pf(particle_file(tmp, d.rank), std::ios::binary);
    sim.particles->dem->write_state(pf);
    pf.flush();
    if (!pf) throw std::runtime_error("cannot write checkpoint " + particle_file(tmp, d.rank));
  }
  // The FFT plans of this run (FFTW_MEASURE picks them by timing): a restart imports them so
  // that it executes exactly the same arithmetic, which bit-identity needs.
  fftw_export_wisdom_to_filename(wisdom_file(tmp, d.rank).c_str());
  if (d.rank == 0 && !prog.resolved_config.empty()) {
    std::ofstream(tmp + "/case.toml") << prog.resolved_config;
    std::ofstream(tmp + "/origin.txt") << prog.origin;
  }
  MPI_Barrier(d.comm);
  if (d.rank == 0) {
    // Swap: the last good checkpoint survives as checkpoint.old until the new one is in place.
    fs::remove_all(old);
    if (fs::exists(final_dir)) fs::rename(final_dir, old);
    fs::rename(tmp, final_dir);
    fs::remove_all(old);
  }
  MPI_Barrier(d.comm);
}

void read_checkpoint(Simulation& sim, RunProgress& prog, const std::string& checkpoint_dir) {
  const Decomp& d = sim.decomp;
  std::string dir = checkpoint_dir;
  if (!fs::exists(rank_file(dir, d.rank)) && fs::exists(dir + ".old")) dir += ".old";
  BinaryReader r{std::ifstream(rank_file(dir, d.rank), std::ios::binary), rank_file(dir, d.rank)};
  if (!r.f) throw std::runtime_error("no checkpoint file " + r.path + " (was it written with " +
                                     std::to_string(d.size) + " ranks?)");
  char magic[8];
  r.f.read(magic, sizeof magic);
  const bool v02 = r.f && std::equal(magic, magic + 8, kMagic02);
  const bool v03 = r.f && std::equal(magic, magic + 8, kMagic03);
  const bool v04 = r.f && std::equal(magic, magic + 8, kMagic04);
  if (!r.f || !(v02 || v03 || v04 || std::equal(magic, magic + 8, kMagic)))
    throw std::runtime_error(r.path + " is not a turbid checkpoint");
  const int nx = r.get<std::int32_t>(), ny = r.get<std::int32_t>(), nz = r.get<std::int32_t>();
  const int size = r.get<std::int32_t>(), rank = r.get<std::int32_t>();
  // Format 02 did not record its process grid: it was then most likely the automatic x-first one.
  int px = 0, pz = 0;
  if (v02) x_first_process_grid(sim.grid, size, px, pz);
  else {
    px = r.get<std::int32_t>();
    pz = r.get<std::int32_t>();
  }
  const int ns = r.get<std::int32_t>();
  if (nx != sim.grid.nx || ny != sim.grid.ny || nz != sim.grid.nz)
    throw std::runtime_error("checkpoint grid " + std::to_string(nx) + "x" + std::to_string(ny) + "x" +
                             std::to_string(nz) + " differs from the case grid");
  if (size != d.size || rank != d.rank)
    throw std::runtime_error("checkpoint was written with " + std::to_string(size) + " ranks; this run has " +
                             std::to_string(d.size));
  if (px != d.px || pz != d.pz)
    throw std::runtime_error("checkpoint was written with a " + std::to_string(px) + " x " + std::to_string(pz) +
                             (v02 ? " process grid (format 02, which did not record it: the automatic grid of then)"
                                  : " process grid") +
                             "; this run has " + std::to_string(d.px) + " x " + std::to_string(d.pz) +
                             ": set grid.ranks = [" + std::to_string(px) + ", " + std::to_string(pz) + "]");
  if (ns != int(sim.st.c.size())) throw std::runtime_error("checkpoint has a different number of scalars");
  sim.st.time = r.get<double>();
  sim.st.dt = r.get<double>();
  sim.st.step = long(r.get<std::int64_t>());
  for (ScalarBudget& b : sim.st.budget) {
    b.inflow = r.get<double>();
    b.outflow = r.get<double>();
    b.deposited = r.get<double>();
    b.eroded = r.get<double>();
  }
  for (auto& dep : sim.st.deposit) {
    std::vector<double> a = r.get_vec();
    if (a.size() != dep.size()) throw std::runtime_error("checkpoint deposit map size mismatch");
    dep = std::move(a);
  }
  const auto nout = r.get<std::uint64_t>();
  sim.st.outflow_velocity.resize(nout);
  for (auto& v : sim.st.outflow_velocity) v = r.get_vec();
  for (Field* f : fields_of(sim)) {
    const std::vector<double> a = r.get_vec();
    if (a.size() != f->a.size()) throw std::runtime_error("checkpoint field size mismatch");
    std::copy(a.begin(), a.end(), f->a.begin());
  }
  prog.next_output = r.get<double>();
  prog.next_snapshot = r.get<double>();
  prog.next_checkpoint = r.get<double>();
  prog.snapshots_written = r.get<std::int32_t>();
  prog.samples_done = r.get<std::int32_t>();
  prog.front_t = r.get_vec();
  prog.front_x = r.get_vec();
  const auto nsnap = r.get<std::uint64_t>();
  prog.snapshot_files.clear();
  for (std::uint64_t q = 0; q < nsnap; ++q) {
    const double t = r.get<double>();
    prog.snapshot_files.emplace_back(t, r.get_str());
  }
  prog.initial_inventory.clear();
  if (!v02 && !v03) {
    prog.initial_inventory = r.get_vec();
    if (prog.initial_inventory.size() != sim.st.c.size())
      throw std::runtime_error("checkpoint initial inventories do not match the scalars");
  }
  prog.particle_snapshot_files.clear();
  if (!v02 && !v03 && !v04) {
    const auto npsnap = r.get<std::uint64_t>();
    for (std::uint64_t q = 0; q < npsnap; ++q) {
      const double t = r.get<double>();
      prog.particle_snapshot_files.emplace_back(t, r.get_str());
    }
  }
  const std::vector<std::string> pfiles = particle_files(dir);
  if (sim.particles && pfiles.empty())
    throw std::runtime_error("the checkpoint holds no particles, and the case has a [particles] section");
  if (!sim.particles && !pfiles.empty())
    throw std::runtime_error("the checkpoint holds particles, and the case has no [particles] section");
  if (sim.particles) sim.particles->dem->read_state(pfiles);
}

std::string checkpoint_case_file(const std::string& checkpoint_dir) {
  for (const std::string& dir : {checkpoint_dir, checkpoint_dir + ".old"})
    if (fs::exists(dir + "/case.toml")) return dir + "/case.toml";
  return "";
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
  std::string dir = checkpoint_dir;
  if (!fs::exists(wisdom_file(dir, rank)) && fs::exists(dir + ".old")) dir += ".old";
  return fftw_import_wisdom_from_filename(wisdom_file(dir, rank).c_str()) != 0;
}

}  // namespace turbid
