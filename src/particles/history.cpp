#include "particles/history.hpp"

#include <algorithm>

#include "particles/migration.hpp"

namespace turbid {

void ContactRecords::sort() {
  std::sort(items.begin(), items.end(), [](const ContactRecord& a, const ContactRecord& b) {
    return a.owner != b.owner ? a.owner < b.owner : a.partner < b.partner;
  });
}

Vec3 ContactRecords::find(int64_t owner, int64_t partner) const {
  if (items.empty()) return {};
  auto it = std::lower_bound(items.begin(), items.end(), std::pair{owner, partner},
                             [](const ContactRecord& r, const std::pair<int64_t, int64_t>& k) {
                               return r.owner != k.first ? r.owner < k.first : r.partner < k.second;
                             });
  if (it != items.end() && it->owner == owner && it->partner == partner) return it->xi;
  return {};
}

namespace {
bool nonzero(const Vec3& v) { return v.x != 0 || v.y != 0 || v.z != 0; }
}  // namespace

void HistorySnapshot::take(const ParticleStore& p, PairList& pairs, WallList& walls) {
  std::swap(pairs_, pairs);
  std::swap(walls_, walls);
  n_local_ = pairs_.offset.empty() ? 0 : pairs_.offset.size() - 1;
  ids_.assign(p.id.begin(), p.id.end());
  int64_t max_id = -1;
  for (int64_t id : ids_) max_id = std::max(max_id, id);
  if (index_of_id_.size() < static_cast<size_t>(max_id + 1)) index_of_id_.resize(static_cast<size_t>(max_id + 1), -1);
  // A particle can be in the store twice, as a local and as its own periodic image (a ghost,
  // same id), or as two images: the id maps to the local, whose entries hold its list.
  for (size_t i = ids_.size(); i-- > 0;) index_of_id_[static_cast<size_t>(ids_[i])] = static_cast<int32_t>(i);
  valid_ = true;
}

void HistorySnapshot::collect_leaving(const ParticleStore& p, const DemPartition& part, ContactRecords& out) const {
  if (!valid_) return;
  const size_t n = std::min(n_local_, p.n_local);
  std::vector<char> leaves(n_local_, 0);
  bool any = false;
  for (size_t i = 0; i < n; ++i) any |= (leaves[i] = !part.owns(p.pos[i]));
  if (!any) return;
  for (size_t a = 0; a < n_local_; ++a)
    for (uint32_t e = pairs_.offset[a]; e < pairs_.offset[a + 1]; ++e) {
      const Vec3& xi = pairs_.history[e];
      if (!nonzero(xi)) continue;
      const uint32_t b = pairs_.partner[e];
      if (leaves[a]) out.items.push_back({ids_[a], ids_[b], xi});
      if (b < n_local_ && leaves[b]) out.items.push_back({ids_[b], ids_[a], -xi});
    }
  for (size_t e = 0; e < walls_.size(); ++e)
    if (leaves[walls_.particle[e]] && nonzero(walls_.history[e]))
      out.items.push_back({ids_[walls_.particle[e]], wall_partner_id(walls_.wall[e]), walls_.history[e]});
}

void HistorySnapshot::restore(const ParticleStore& p, PairList& pairs, WallList& walls, const ContactRecords& migrated) {
  if (!valid_ && migrated.items.empty()) return;
  const int32_t nl_old = static_cast<int32_t>(n_local_);
  // xi of the old pair of particles a and b (old indices oa, ob; ids ia, ib) seen from a, if the
  // old lists hold it. Partners compare by id: the partner may have been a periodic image.
  auto from_old = [&](int32_t oa, int32_t ob, int64_t ia, int64_t ib, Vec3& xi) {
    if (oa < 0 || ob < 0) return false;
    if (oa < nl_old)
      for (uint32_t e = pairs_.offset[oa]; e < pairs_.offset[oa + 1]; ++e)
        if (ids_[pairs_.partner[e]] == ib) {
          xi = pairs_.history[e];
          return true;
        }
    if (ob < nl_old)
      for (uint32_t e = pairs_.offset[ob]; e < pairs_.offset[ob + 1]; ++e)
        if (ids_[pairs_.partner[e]] == ia) {
          xi = -pairs_.history[e];
          return true;
        }
    return false;
  };
  for (size_t a = 0; a + 1 < pairs.offset.size(); ++a) {
    const int32_t oa = valid_ ? old_index(p.id[a]) : -1;
    for (uint32_t e = pairs.offset[a]; e < pairs.offset[a + 1]; ++e) {
      const uint32_t b = pairs.partner[e];
      const double rs = p.radius[a] + p.radius[b];
      if (norm2(p.pos[b] - p.pos[a]) >= rs * rs) continue;  // not touching: no history
      Vec3 xi{};
      if (!(valid_ && from_old(oa, old_index(p.id[b]), p.id[a], p.id[b], xi))) xi = migrated.find(p.id[a], p.id[b]);
      pairs.history[e] = xi;
      pairs.touching[e] = 1;
    }
  }
  for (size_t e = 0; e < walls.size(); ++e) {
    const uint32_t i = walls.particle[e];
    Vec3 xi{};
    const int32_t oi = valid_ ? old_index(p.id[i]) : -1;
    bool found = false;
    if (oi >= 0 && oi < nl_old) {
      auto lo = std::lower_bound(walls_.particle.begin(), walls_.particle.end(), static_cast<uint32_t>(oi));
      for (size_t k = static_cast<size_t>(lo - walls_.particle.begin()); k < walls_.size() && walls_.particle[k] == static_cast<uint32_t>(oi); ++k)
        if (walls_.wall[k] == walls.wall[e]) {
          xi = walls_.history[k];
          found = true;
        }
    }
    if (!found) xi = migrated.find(p.id[i], wall_partner_id(walls.wall[e]));
    walls.history[e] = xi;
  }
  for (int64_t id : ids_) index_of_id_[static_cast<size_t>(id)] = -1;
  valid_ = false;
}

}  // namespace turbid
