// The DEM's checkpoint: one binary stream per rank (DemSystem::write_state, read_state).
//   counters and injectors (the same on every rank, except the removal counters)
//   the particle store, locals then ghosts, every array (ParticleStore::for_each_array)
//   pair list, wall list, ghost plan, list and force flags, contact statistics
//   the open contacts of the locals as records (owner id, partner id, xi), for a restart on
//   another rank count, which keeps only the locals a rank owns and builds new lists
#include <algorithm>
#include <cstdint>
#include <fstream>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "particles/dem_system.hpp"

namespace turbid {

namespace {

constexpr char kDemMagic[8] = {'T', 'U', 'R', 'B', 'D', 'E', 'M', '1'};

template <class T>
void put(std::ostream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
void put_vec(std::ostream& o, const std::vector<T>& v) {
  put(o, std::uint64_t(v.size()));
  o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}

struct In {
  std::ifstream f;
  std::string path;
  template <class T>
  T get() {
    T v{};
    f.read(reinterpret_cast<char*>(&v), sizeof v);
    check();
    return v;
  }
  template <class T>
  void get_vec(std::vector<T>& v) {
    const auto n = get<std::uint64_t>();
    if (n > (std::uint64_t(1) << 40) / sizeof(T)) throw std::runtime_error("particle checkpoint " + path + " is corrupt");
    v.resize(n);
    f.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    check();
  }
  void check() const {
    if (!f) throw std::runtime_error("particle checkpoint " + path + " is truncated");
  }
};

bool nonzero(const Vec3& v) { return v.x != 0 || v.y != 0 || v.z != 0; }

}  // namespace

void DemSystem::write_state(std::ostream& o) const {
  o.write(kDemMagic, sizeof kDemMagic);
  put(o, std::int32_t(part_.size));
  put(o, t_);
  put(o, r_max_);
  for (long v : {steps_, next_id_, injected_, removed_, unplaced_, rebuilds_}) put(o, std::int64_t(v));
  for (long v : removed_by_face_) put(o, std::int64_t(v));
  put(o, removed_mass_);
  put(o, std::uint64_t(injectors_.size()));
  for (const Injector& inj : injectors_) {
    const InjectorState s = inj.state();
    for (uint64_t w : s.rng) put(o, w);
    put(o, std::uint8_t(s.done_once));
    put(o, s.next_batch);
    put(o, s.owed_number);
    put(o, s.owed_mass);
  }
  put(o, std::uint64_t(p_.n_local));
  p_.for_each_array([&o](const auto& v) { put_vec(o, v); });
  put_vec(o, pairs_.offset);
  put_vec(o, pairs_.partner);
  put_vec(o, pairs_.history);
  put_vec(o, pairs_.touching);
  put_vec(o, wall_list_.particle);
  put_vec(o, wall_list_.wall);
  put_vec(o, wall_list_.history);
  for (size_t k = 0; k < 4; ++k) {
    put_vec(o, ghosts_.send[k]);
    put(o, ghosts_.shift[k]);
    put(o, std::uint64_t(ghosts_.recv_start[k]));
    put(o, std::uint64_t(ghosts_.recv_count[k]));
  }
  for (bool b : {lists_valid_, forces_valid_, rebuild_due_}) put(o, std::uint8_t(b));
  put(o, std::uint64_t(stats_.particle_contacts));
  put(o, std::uint64_t(stats_.wall_contacts));
  put(o, stats_.max_overlap_ratio);
  // The open contacts of the locals, seen from each of them (a pair of locals twice).
  std::vector<ContactRecord> rec;
  if (lists_valid_) {
    for (size_t a = 0; a + 1 < pairs_.offset.size(); ++a)
      for (uint32_t e = pairs_.offset[a]; e < pairs_.offset[a + 1]; ++e) {
        const Vec3& xi = pairs_.history[e];
        if (!pairs_.touching[e] || !nonzero(xi)) continue;  // an absent record reads as zero
        const uint32_t b = pairs_.partner[e];
        rec.push_back({p_.id[a], p_.id[b], xi});
        if (b < p_.n_local) rec.push_back({p_.id[b], p_.id[a], -xi});
      }
    for (size_t e = 0; e < wall_list_.size(); ++e)
      if (nonzero(wall_list_.history[e]))
        rec.push_back({p_.id[wall_list_.particle[e]], wall_partner_id(wall_list_.wall[e]), wall_list_.history[e]});
  }
  put_vec(o, rec);
}

void DemSystem::read_state(const std::vector<std::string>& files) {
  const bool same_layout = files.size() == static_cast<size_t>(part_.size);
  detach_lists();
  p_.n_local = 0;
  p_.resize(0);
  restart_records_.items.clear();
  removed_ = 0;
  removed_mass_ = 0;
  removed_by_face_.fill(0);
  for (size_t fi = 0; fi < files.size(); ++fi) {
    // On the rank count of the checkpoint a rank reads its own file only.
    if (same_layout && fi != static_cast<size_t>(part_.rank)) continue;
    In in{std::ifstream(files[fi], std::ios::binary), files[fi]};
    if (!in.f) throw std::runtime_error("no particle checkpoint file " + files[fi]);
    char magic[8];
    in.f.read(magic, sizeof magic);
    if (!in.f || !std::equal(magic, magic + 8, kDemMagic))
      throw std::runtime_error(files[fi] + " is not a turbid particle checkpoint");
    const int written_by = in.get<std::int32_t>();
    if (written_by != static_cast<int>(files.size()))
      throw std::runtime_error(files[fi] + " was written by a run of " + std::to_string(written_by) +
                               " rank(s), and the checkpoint holds " + std::to_string(files.size()) + " particle files");
    const bool mine = same_layout || part_.rank == 0;  // takes this file's removal counters
    t_ = in.get<double>();
    r_max_ = std::max(r_max_, in.get<double>());
    long* counters[6] = {&steps_, &next_id_, &injected_, nullptr, &unplaced_, &rebuilds_};
    for (long* c : counters) {
      const long v = long(in.get<std::int64_t>());
      if (c) *c = v;
      else if (mine) removed_ += v;
    }
    for (long& f : removed_by_face_) {
      const long v = long(in.get<std::int64_t>());
      if (mine) f += v;
    }
    const double mass = in.get<double>();
    if (mine) removed_mass_ += mass;
    const auto n_inj = in.get<std::uint64_t>();
    if (n_inj != injectors_.size())
      throw std::runtime_error(files[fi] + " holds " + std::to_string(n_inj) + " injector(s); the case has " +
                               std::to_string(injectors_.size()));
    for (Injector& inj : injectors_) {
      InjectorState s;
      for (uint64_t& w : s.rng) w = in.get<uint64_t>();
      s.done_once = in.get<std::uint8_t>() != 0;
      s.next_batch = in.get<double>();
      s.owed_number = in.get<double>();
      s.owed_mass = in.get<double>();
      inj.set_state(s);
    }
    ParticleStore q;
    const size_t n_local = in.get<std::uint64_t>();
    q.for_each_array([&in](auto& v) { in.get_vec(v); });
    const size_t n_total = q.id.size();
    bool sizes_ok = n_local <= n_total;
    q.for_each_array([&](const auto& v) { sizes_ok = sizes_ok && v.size() == n_total; });
    if (!sizes_ok) throw std::runtime_error("particle checkpoint " + files[fi] + " is corrupt");
    q.n_local = n_local;
    PairList pairs;
    WallList walls;
    GhostPlan ghosts;
    in.get_vec(pairs.offset);
    in.get_vec(pairs.partner);
    in.get_vec(pairs.history);
    in.get_vec(pairs.touching);
    in.get_vec(walls.particle);
    in.get_vec(walls.wall);
    in.get_vec(walls.history);
    for (size_t k = 0; k < 4; ++k) {
      in.get_vec(ghosts.send[k]);
      ghosts.shift[k] = in.get<Vec3>();
      ghosts.recv_start[k] = in.get<std::uint64_t>();
      ghosts.recv_count[k] = in.get<std::uint64_t>();
    }
    bool flags[3];
    for (bool& b : flags) b = in.get<std::uint8_t>() != 0;
    ContactStats stats;
    stats.particle_contacts = in.get<std::uint64_t>();
    stats.wall_contacts = in.get<std::uint64_t>();
    stats.max_overlap_ratio = in.get<double>();
    std::vector<ContactRecord> rec;
    in.get_vec(rec);
    for (size_t i = 0; i < n_total; ++i) r_max_ = std::max(r_max_, q.radius[i]);
    if (same_layout) {
      // Exactly the state this rank had: the run continues as if never stopped.
      p_ = std::move(q);
      pairs_ = std::move(pairs);
      wall_list_ = std::move(walls);
      ghosts_ = std::move(ghosts);
      lists_valid_ = flags[0];
      forces_valid_ = flags[1];
      rebuild_due_ = flags[2];
      stats_ = stats;
      restart_records_.items = std::move(rec);  // used only if the lists were not valid
      continue;
    }
    // Another rank count: this rank's particles from every file, their contacts as records.
    std::vector<int64_t> kept;
    for (size_t i = 0; i < n_local; ++i) {
      if (!part_.owns(q.pos[i])) continue;
      const size_t k = p_.n_total();
      p_.resize(k + 1);
      p_.n_local = k + 1;
      p_.copy_from(k, q, i);
      p_.force[k] = {};
      p_.torque[k] = {};
      kept.push_back(p_.id[k]);
    }
    std::sort(kept.begin(), kept.end());
    for (const ContactRecord& r : rec)
      if (std::binary_search(kept.begin(), kept.end(), r.owner)) restart_records_.items.push_back(r);
  }
  if (!same_layout) {
    lists_valid_ = false;
    forces_valid_ = false;
    rebuild_due_ = true;
  }
}

}  // namespace turbid
