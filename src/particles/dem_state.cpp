// The DEM's checkpoint: one binary stream per rank (DemSystem::write_state, read_state).
//   counters and injectors (the same on every rank, except the removal counters)
//   the particle store, locals then ghosts, every array (ParticleStore::for_each_array, the
//   sub-grid velocity of the Langevin dispersion included)
//   pair list, wall list, ghost plan, list and force flags, contact statistics
//   the open contacts of the locals as records (owner id, partner id, xi), for a restart on
//   another rank count, which keeps only the locals a rank owns and builds new lists
#include <algorithm>
#include <cstdint>
#include <fstream>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>

#include "core/binary_io.hpp"
#include "particles/dem_system.hpp"

namespace turbid {

namespace {

// 3: with the fluid arrays; 4: with the particles' sub-grid velocity; 5: with the mass per size
// bin; 6: with the coupled forces
constexpr char kDemMagic[8] = {'T', 'U', 'R', 'B', 'D', 'E', 'M', '6'};

bool nonzero(const Vec3& v) { return v.x != 0 || v.y != 0 || v.z != 0; }

}  // namespace

void DemSystem::write_state(std::ostream& o) const {
  o.write(kDemMagic, sizeof kDemMagic);
  BinaryWriter w{o};
  w.put(std::int32_t(part_.size));
  w.put(t_);
  w.put(r_max_);
  for (long v : {steps_, next_id_, injected_, removed_, unplaced_, rebuilds_}) w.put(std::int64_t(v));
  for (long v : removed_by_face_) w.put(std::int64_t(v));
  w.put(removed_mass_);
  w.put_vec(injected_by_bin_);
  w.put_vec(removed_by_bin_);
  w.put(std::uint64_t(injectors_.size()));
  for (const Injector& inj : injectors_) {
    const InjectorState s = inj.state();
    for (uint64_t word : s.rng) w.put(word);
    w.put(std::uint8_t(s.done_once));
    w.put(s.next_batch);
    w.put(s.owed_number);
    w.put(s.owed_mass);
  }
  w.put(std::uint64_t(p_.n_local));
  p_.for_each_array([&w](const auto& v) { w.put_vec(v); });
  w.put_vec(pairs_.offset);
  w.put_vec(pairs_.partner);
  w.put_vec(pairs_.history);
  w.put_vec(pairs_.touching);
  w.put_vec(wall_list_.particle);
  w.put_vec(wall_list_.wall);
  w.put_vec(wall_list_.history);
  for (size_t k = 0; k < 4; ++k) {
    w.put_vec(ghosts_.send[k]);
    w.put(ghosts_.shift[k]);
    w.put(std::uint64_t(ghosts_.recv_start[k]));
    w.put(std::uint64_t(ghosts_.recv_count[k]));
  }
  for (bool b : {lists_valid_, forces_valid_, rebuild_due_}) w.put(std::uint8_t(b));
  w.put(std::uint64_t(stats_.particle_contacts));
  w.put(std::uint64_t(stats_.wall_contacts));
  w.put(stats_.max_overlap_ratio);
  w.put_vec(fluid_.u_fluid);  // what the fluid did over the last kick (empty without coupling)
  w.put_vec(fluid_.accel);
  w.put_vec(fluid_.rate);
  w.put_vec(fluid_.inertia);
  w.put_vec(fluid_.coupled);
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
  w.put_vec(rec);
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
  std::fill(injected_by_bin_.begin(), injected_by_bin_.end(), 0.0);
  std::fill(removed_by_bin_.begin(), removed_by_bin_.end(), 0.0);
  bool forces_of_files = true;  // every file held the forces of its particles' last step
  for (size_t fi = 0; fi < files.size(); ++fi) {
    // On the rank count of the checkpoint a rank reads its own file only.
    if (same_layout && fi != static_cast<size_t>(part_.rank)) continue;
    BinaryReader in{std::ifstream(files[fi], std::ios::binary), files[fi], "particle checkpoint"};
    if (!in.f) throw std::runtime_error("no particle checkpoint file " + files[fi]);
    char magic[8];
    in.f.read(magic, sizeof magic);
    if (in.f && std::equal(magic, magic + 7, kDemMagic) && magic[7] != kDemMagic[7])
      throw std::runtime_error(files[fi] + " is a particle checkpoint of format " + std::string(1, magic[7]) +
                               "; this turbid reads format " + std::string(1, kDemMagic[7]));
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
    for (std::vector<double>* ledger : {&injected_by_bin_, &removed_by_bin_}) {
      std::vector<double> v;
      in.read_into(v);
      if (v.size() != ledger->size())
        throw std::runtime_error(files[fi] + " holds " + std::to_string(v.size()) + " particle size bin(s); the case has " +
                                 std::to_string(ledger->size()));
      if (mine)
        for (size_t b = 0; b < v.size(); ++b) (*ledger)[b] += v[b];
    }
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
    q.for_each_array([&in](auto& v) { in.read_into(v); });
    const size_t n_total = q.id.size();
    bool sizes_ok = n_local <= n_total;
    q.for_each_array([&](const auto& v) { sizes_ok = sizes_ok && v.size() == n_total; });
    if (!sizes_ok) throw std::runtime_error("particle checkpoint " + files[fi] + " is corrupt");
    q.n_local = n_local;
    PairList pairs;
    WallList walls;
    GhostPlan ghosts;
    in.read_into(pairs.offset);
    in.read_into(pairs.partner);
    in.read_into(pairs.history);
    in.read_into(pairs.touching);
    in.read_into(walls.particle);
    in.read_into(walls.wall);
    in.read_into(walls.history);
    for (size_t k = 0; k < 4; ++k) {
      in.read_into(ghosts.send[k]);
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
    FluidRelaxation fluid;
    in.read_into(fluid.u_fluid);
    in.read_into(fluid.accel);
    in.read_into(fluid.rate);
    in.read_into(fluid.inertia);
    in.read_into(fluid.coupled);
    std::vector<ContactRecord> rec;
    in.read_into(rec);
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
      fluid_ = std::move(fluid);
      // A case coupled now and not then (or the other way) evaluates the forces anew.
      if (fluid_hook_ && fluid_.rate.size() != p_.n_local) forces_valid_ = false;
      restart_records_.items = std::move(rec);  // used only if the lists were not valid
      continue;
    }
    // Another rank count: this rank's particles from every file, their contacts as records.
    forces_of_files = forces_of_files && flags[1];
    std::vector<int64_t> kept;
    for (size_t i = 0; i < n_local; ++i) {
      if (!part_.owns(q.pos[i])) continue;
      const size_t k = p_.n_total();
      p_.resize(k + 1);
      p_.n_local = k + 1;
      // With its force and torque: the next half kick uses the forces of the step that ended
      // (a re-evaluation now would take the damping at the full-step velocity, not the half-step
      // one of the Verlet step, and differ by O(dt)).
      p_.copy_from(k, q, i);
      kept.push_back(p_.id[k]);
    }
    std::sort(kept.begin(), kept.end());
    for (const ContactRecord& r : rec)
      if (std::binary_search(kept.begin(), kept.end(), r.owner)) restart_records_.items.push_back(r);
  }
  if (!same_layout) {
    lists_valid_ = false;
    // The contact forces go on; with the fluid coupled the build evaluates them anew (the
    // fluid's part from the restart's fluid field: equal to O(dt), not to round-off).
    forces_valid_ = forces_of_files && !fluid_hook_;
    rebuild_due_ = true;
  }
}

}  // namespace turbid
