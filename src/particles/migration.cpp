#include "particles/migration.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace turbid {

int DemPartition::owner_of(const Vec3& x) const {
  auto block = [](double v, double lo, double hi, int n, const std::vector<double>& edges) {
    int c = 0;
    if (edges.empty()) c = static_cast<int>(std::floor((v - lo) / (hi - lo) * n));
    else c = static_cast<int>(std::upper_bound(edges.begin() + 1, edges.end() - 1, v) - (edges.begin() + 1));
    return c < 0 ? 0 : (c >= n ? n - 1 : c);
  };
  return block(x.x, box_lo.x, box_hi.x, px, x_edges) * pz + block(x.z, box_lo.z, box_hi.z, pz, z_edges);
}

DemPartition make_partition(MPI_Comm comm, const Vec3& lo, const Vec3& hi, int px, int pz) {
  DemPartition d;
  d.comm = comm;
  MPI_Comm_rank(comm, &d.rank);
  MPI_Comm_size(comm, &d.size);
  int dims[2] = {px > 0 ? px : 0, pz > 0 ? pz : 0};
  MPI_Dims_create(d.size, 2, dims);
  d.px = dims[0];
  d.pz = dims[1];
  d.cx = d.rank / d.pz;
  d.cz = d.rank % d.pz;
  d.box_lo = lo;
  d.box_hi = hi;
  const double lx = (hi.x - lo.x) / d.px, lz = (hi.z - lo.z) / d.pz;
  d.x_lo = lo.x + d.cx * lx;
  d.x_hi = d.cx == d.px - 1 ? hi.x : lo.x + (d.cx + 1) * lx;
  d.z_lo = lo.z + d.cz * lz;
  d.z_hi = d.cz == d.pz - 1 ? hi.z : lo.z + (d.cz + 1) * lz;
  auto rank_of = [&](int cx, int cz) { return cx * d.pz + cz; };
  if (d.cx > 0) d.west = rank_of(d.cx - 1, d.cz);
  if (d.cx < d.px - 1) d.east = rank_of(d.cx + 1, d.cz);
  if (d.cz > 0) d.south = rank_of(d.cx, d.cz - 1);
  if (d.cz < d.pz - 1) d.north = rank_of(d.cx, d.cz + 1);
  return d;
}

DemPartition make_partition(MPI_Comm comm, const Vec3& lo, const Vec3& hi, std::vector<double> x_edges,
                            std::vector<double> z_edges, bool periodic_x, bool periodic_z) {
  const int px = static_cast<int>(x_edges.size()) - 1, pz = static_cast<int>(z_edges.size()) - 1;
  DemPartition d = make_partition(comm, lo, hi, px, pz);
  d.x_edges = std::move(x_edges);
  d.z_edges = std::move(z_edges);
  d.x_lo = d.x_edges[static_cast<size_t>(d.cx)];
  d.x_hi = d.x_edges[static_cast<size_t>(d.cx + 1)];
  d.z_lo = d.z_edges[static_cast<size_t>(d.cz)];
  d.z_hi = d.z_edges[static_cast<size_t>(d.cz + 1)];
  d.periodic_x = periodic_x;
  d.periodic_z = periodic_z;
  auto rank_of = [&](int cx, int cz) { return cx * d.pz + cz; };
  if (periodic_x) {
    d.west = rank_of((d.cx + d.px - 1) % d.px, d.cz);
    d.east = rank_of((d.cx + 1) % d.px, d.cz);
  }
  if (periodic_z) {
    d.south = rank_of(d.cx, (d.cz + d.pz - 1) % d.pz);
    d.north = rank_of(d.cx, (d.cz + 1) % d.pz);
  }
  return d;
}

namespace {
// Message layouts: a ghost is 15 doubles (id, radius, 1/m, 1/I, material, weight, x, v, w), a
// migrating particle adds its injection time and sub-grid velocity; a contact record is tag + 5.
constexpr size_t kGhostDoubles = 15, kRecordDoubles = 5;

double bits(int64_t v) { double d; std::memcpy(&d, &v, sizeof d); return d; }
int64_t unbits(double d) { int64_t v; std::memcpy(&v, &d, sizeof v); return v; }
void put(std::vector<double>& b, const Vec3& v) { b.insert(b.end(), {v.x, v.y, v.z}); }
Vec3 get3(const double*& s) { Vec3 v{s[0], s[1], s[2]}; s += 3; return v; }

void pack_particle(const ParticleStore& p, size_t i, std::vector<double>& b, bool full, const Vec3& shift = {}) {
  b.push_back(bits(p.id[i]));
  b.insert(b.end(), {p.radius[i], p.inv_mass[i], p.inv_inertia[i], static_cast<double>(p.material[i]),
                     static_cast<double>(p.weight[i])});
  put(b, p.pos[i] + shift);
  put(b, p.vel[i]);
  put(b, p.omega[i]);
  if (full) {
    b.push_back(p.t_inject[i]);
    put(b, p.sgs_velocity[i]);
  }
}
// Appends one particle from s (advances s).
void unpack_particle(ParticleStore& p, const double*& s, bool full) {
  const size_t i = p.n_total();
  p.resize(i + 1);
  p.id[i] = unbits(s[0]);
  p.radius[i] = s[1];
  p.inv_mass[i] = s[2];
  p.inv_inertia[i] = s[3];
  p.material[i] = static_cast<int32_t>(s[4]);
  p.weight[i] = static_cast<float>(s[5]);
  s += 6;
  p.pos[i] = get3(s);
  p.vel[i] = get3(s);
  p.omega[i] = get3(s);
  p.pos_at_build[i] = p.pos[i];
  p.force[i] = {};
  p.torque[i] = {};
  p.t_inject[i] = full ? *s++ : 0.0;
  p.sgs_velocity[i] = full ? get3(s) : Vec3{};
}

std::vector<double> alltoallv(MPI_Comm comm, int size, const std::vector<std::vector<double>>& out) {
  std::vector<int> sc(size), rc(size), sd(size), rd(size);
  std::vector<double> sb;
  for (int r = 0; r < size; ++r) {
    sd[r] = static_cast<int>(sb.size());
    sc[r] = static_cast<int>(out[r].size());
    sb.insert(sb.end(), out[r].begin(), out[r].end());
  }
  MPI_Alltoall(sc.data(), 1, MPI_INT, rc.data(), 1, MPI_INT, comm);
  int total = 0;
  for (int r = 0; r < size; ++r) {
    rd[r] = total;
    total += rc[r];
  }
  std::vector<double> rb(static_cast<size_t>(total));
  MPI_Alltoallv(sb.data(), sc.data(), sd.data(), MPI_DOUBLE, rb.data(), rc.data(), rd.data(), MPI_DOUBLE, comm);
  return rb;
}
}  // namespace

size_t migrate(ParticleStore& p, ContactRecords& rec, const DemPartition& part) {
  p.drop_ghosts();
  if (part.size == 1) return 0;
  std::vector<std::vector<double>> out(static_cast<size_t>(part.size));
  std::vector<int> dest(p.n_local, part.rank);
  size_t kept = 0, left = 0;
  for (size_t i = 0; i < p.n_local; ++i) {
    dest[i] = part.owner_of(p.pos[i]);
    if (dest[i] != part.rank) {
      out[static_cast<size_t>(dest[i])].push_back(0.0);  // tag: particle
      pack_particle(p, i, out[static_cast<size_t>(dest[i])], true);
      ++left;
    }
  }
  if (left > 0) {
    // Records follow their owner: index leaving ids by destination.
    std::vector<std::pair<int64_t, int>> leaving;
    for (size_t i = 0; i < p.n_local; ++i)
      if (dest[i] != part.rank) leaving.emplace_back(p.id[i], dest[i]);
    std::sort(leaving.begin(), leaving.end());
    std::vector<ContactRecord> stay;
    for (const auto& r : rec.items) {
      auto it = std::lower_bound(leaving.begin(), leaving.end(), std::pair<int64_t, int>{r.owner, -1});
      if (it != leaving.end() && it->first == r.owner) {
        auto& b = out[static_cast<size_t>(it->second)];
        b.insert(b.end(), {1.0, bits(r.owner), bits(r.partner), r.xi.x, r.xi.y, r.xi.z});
      } else {
        stay.push_back(r);
      }
    }
    rec.items.swap(stay);
  }
  for (size_t i = 0; i < p.n_local; ++i)
    if (dest[i] == part.rank) p.copy(kept++, i);
  p.n_local = kept;
  p.resize(kept);
  const std::vector<double> in = alltoallv(part.comm, part.size, out);
  for (const double* s = in.data(); s < in.data() + in.size();) {
    if (*s++ == 0.0) {
      unpack_particle(p, s, true);
      p.n_local = p.n_total();
    } else {
      rec.items.push_back({unbits(s[0]), unbits(s[1]), {s[2], s[3], s[4]}});
      s += kRecordDoubles;
    }
  }
  return left;
}

namespace {
// One exchange direction: send list to `to`, receive from `from`.
size_t sendrecv(MPI_Comm comm, const std::vector<double>& out, int to, std::vector<double>& in, int from) {
  int ns = static_cast<int>(out.size()), nr = 0;
  MPI_Sendrecv(&ns, 1, MPI_INT, to, 11, &nr, 1, MPI_INT, from, 11, comm, MPI_STATUS_IGNORE);
  in.resize(static_cast<size_t>(nr));
  MPI_Sendrecv(out.data(), ns, MPI_DOUBLE, to, 12, in.data(), nr, MPI_DOUBLE, from, 12, comm, MPI_STATUS_IGNORE);
  return static_cast<size_t>(nr);
}
}  // namespace

void exchange_ghosts(ParticleStore& p, const DemPartition& part, double width, GhostPlan& plan) {
  p.drop_ghosts();
  for (auto& s : plan.send) s.clear();
  plan.recv_start.fill(0);
  plan.recv_count.fill(0);
  plan.shift.fill(Vec3{});
  if (!part.exchanges()) return;
  const int to[4] = {part.west, part.east, part.south, part.north};
  const int from[4] = {part.east, part.west, part.north, part.south};
  // A ghost sent across a periodic face is the image one period away.
  const double lx = part.box_hi.x - part.box_lo.x, lz = part.box_hi.z - part.box_lo.z;
  if (part.periodic_x && part.cx == 0) plan.shift[0].x = lx;
  if (part.periodic_x && part.cx == part.px - 1) plan.shift[1].x = -lx;
  if (part.periodic_z && part.cz == 0) plan.shift[2].z = lz;
  if (part.periodic_z && part.cz == part.pz - 1) plan.shift[3].z = -lz;
  std::vector<double> out, in;
  size_t n = p.n_total();
  for (int stage = 0; stage < 4; ++stage) {
    // Both x sends use the locals only (a ghost must not go back where it came from); the z
    // sends also forward the x ghosts, which covers the corner neighbours.
    if (stage == 2) n = p.n_total();
    auto& list = plan.send[static_cast<size_t>(stage)];
    if (to[stage] != MPI_PROC_NULL)
      for (size_t i = 0; i < n; ++i) {
        const Vec3& x = p.pos[i];
        const bool near = stage == 0 ? x.x < part.x_lo + width
                        : stage == 1 ? x.x >= part.x_hi - width
                        : stage == 2 ? x.z < part.z_lo + width
                                     : x.z >= part.z_hi - width;
        if (near) list.push_back(static_cast<uint32_t>(i));
      }
    out.clear();
    for (uint32_t i : list) pack_particle(p, i, out, false, plan.shift[static_cast<size_t>(stage)]);
    sendrecv(part.comm, out, to[stage], in, from[stage]);
    plan.recv_start[static_cast<size_t>(stage)] = p.n_total();
    for (const double* s = in.data(); s < in.data() + in.size();) unpack_particle(p, s, false);
    plan.recv_count[static_cast<size_t>(stage)] = in.size() / kGhostDoubles;
  }
}

void update_ghosts(ParticleStore& p, const DemPartition& part, const GhostPlan& plan) {
  if (!part.exchanges()) return;
  const int to[4] = {part.west, part.east, part.south, part.north};
  const int from[4] = {part.east, part.west, part.north, part.south};
  std::vector<double> out, in;
  for (size_t stage = 0; stage < 4; ++stage) {
    out.clear();
    for (uint32_t i : plan.send[stage]) {
      put(out, p.pos[i] + plan.shift[stage]);
      put(out, p.vel[i]);
      put(out, p.omega[i]);
    }
    if (to[stage] == MPI_PROC_NULL && from[stage] == MPI_PROC_NULL) continue;
    // Sizes are known from the plan: one message each way, no count exchange.
    in.resize(plan.recv_count[stage] * 9);
    MPI_Sendrecv(out.data(), static_cast<int>(out.size()), MPI_DOUBLE, to[stage], 13, in.data(),
                 static_cast<int>(in.size()), MPI_DOUBLE, from[stage], 13, part.comm, MPI_STATUS_IGNORE);
    const double* s = in.data();
    for (size_t k = 0; k < plan.recv_count[stage]; ++k) {
      const size_t i = plan.recv_start[stage] + k;
      p.pos[i] = get3(s);
      p.vel[i] = get3(s);
      p.omega[i] = get3(s);
    }
  }
}

}  // namespace turbid
