#include "particles/dem_system.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <unordered_map>

#include "core/config_reader.hpp"

namespace turbid {

DemSystem::DemSystem(MPI_Comm comm, DemSettings s)
    : DemSystem(make_partition(comm, s.box_lo, s.box_hi, s.px, s.pz), s) {}

DemSystem::DemSystem(DemPartition part, DemSettings s) : s_(std::move(s)), part_(std::move(part)) {
  table_ = make_contact_table(s_.model, s_.materials, s_.wall_material, s_.particle_props, s_.wall_props);
  for (int f = 0; f < 6; ++f)
    if (s_.face_is_wall[static_cast<size_t>(f)]) walls_.push_back(box_face(f, s_.box_lo, s_.box_hi));
  for (const auto& w : s_.patches) walls_.push_back(w);
  for (const Material& m : s_.materials) {
    fixed_material_.push_back(m.fixed ? 1 : 0);
    has_fixed_ = has_fixed_ || m.fixed;
  }
}

void DemSystem::add_injector(const InjectorSpec& spec) {
  injectors_.emplace_back(spec);
  const Injector& inj = injectors_.back();
  r_max_ = std::max(r_max_, inj.simulated_radius(max_diameter(spec.size)));
}

namespace {
// Hash grid of spheres for the insertion overlap test.
struct SphereHash {
  double h;
  std::unordered_map<int64_t, std::vector<std::pair<Vec3, double>>> cells;
  int64_t key(int i, int j, int k) const {
    return (static_cast<int64_t>(i) * 2097152 + j) * 2097152 + k;
  }
  int idx(double v) const { return static_cast<int>(std::floor(v / h)); }
  void add(const Vec3& x, double r) { cells[key(idx(x.x), idx(x.y), idx(x.z))].push_back({x, r}); }
  bool overlaps(const Vec3& x, double r) const {
    const int i = idx(x.x), j = idx(x.y), k = idx(x.z);
    for (int a = i - 1; a <= i + 1; ++a)
      for (int b = j - 1; b <= j + 1; ++b)
        for (int c = k - 1; c <= k + 1; ++c) {
          auto it = cells.find(key(a, b, c));
          if (it == cells.end()) continue;
          for (const auto& [y, ry] : it->second)
            if (norm2(y - x) < (r + ry) * (r + ry)) return true;
        }
    return false;
  }
};
}  // namespace

size_t DemSystem::insert(Injector& inj, const std::vector<Candidate>& cands) {
  if (cands.empty()) return 0;
  double r_new = 0;
  for (const auto& c : cands) r_new = std::max(r_new, c.radius);
  r_max_ = std::max(r_max_, r_new);
  const double h = 2 * r_max_;
  // Existing local particles near the injection region, and along periodic axes their images
  // one period away (a new particle must not overlap those either); new ones likewise.
  SphereHash existing{h, {}}, batch{h, {}};
  const Vec3 lo = inj.spec().lo, hi = inj.spec().hi;
  const double lx = s_.box_hi.x - s_.box_lo.x, lz = s_.box_hi.z - s_.box_lo.z;
  const int mx = part_.periodic_x ? 1 : 0, mz = part_.periodic_z ? 1 : 0;
  auto add_with_images = [&](SphereHash& hash, const Vec3& x0, double r) {
    for (int a = -mx; a <= mx; ++a)
      for (int c = -mz; c <= mz; ++c) {
        const Vec3 x{x0.x + a * lx, x0.y, x0.z + c * lz};
        if (x.x > lo.x - h && x.x < hi.x + h && x.y > lo.y - h && x.y < hi.y + h && x.z > lo.z - h && x.z < hi.z + h)
          hash.add(x, r);
      }
  };
  for (size_t i = 0; i < p_.n_local; ++i) add_with_images(existing, p_.pos[i], p_.radius[i]);
  std::vector<size_t> pending(cands.size());
  for (size_t k = 0; k < cands.size(); ++k) pending[k] = k;
  std::vector<Vec3> where(cands.size());
  std::vector<int> blocked;
  std::vector<size_t> accepted;
  for (int round = 0; round < inj.spec().max_attempts && !pending.empty(); ++round) {
    blocked.assign(pending.size(), 0);
    for (size_t q = 0; q < pending.size(); ++q) {
      where[pending[q]] = inj.random_position(cands[pending[q]].radius);
      blocked[q] = existing.overlaps(where[pending[q]], cands[pending[q]].radius) ? 1 : 0;
    }
    if (part_.size > 1)
      MPI_Allreduce(MPI_IN_PLACE, blocked.data(), static_cast<int>(blocked.size()), MPI_INT, MPI_MAX, part_.comm);
    std::vector<size_t> still;
    for (size_t q = 0; q < pending.size(); ++q) {
      const size_t k = pending[q];
      if (blocked[q] || batch.overlaps(where[k], cands[k].radius)) {
        still.push_back(k);
      } else {
        add_with_images(batch, where[k], cands[k].radius);
        accepted.push_back(k);
      }
    }
    pending.swap(still);
  }
  const InjectorSpec& sp = inj.spec();
  const double density = s_.materials[static_cast<size_t>(sp.material)].density;
  for (size_t k : accepted) {
    const int64_t pid = next_id_++;
    if (!part_.owns(where[k])) continue;
    detach_lists();
    const size_t i = p_.add(pid, cands[k].radius, density, where[k], cands[k].vel, t_, sp.material, cands[k].weight);
    if (const int b = size_bin(i); b >= 0) injected_by_bin_[size_t(b)] += p_.mass(i);
  }
  forces_valid_ = false;
  rebuild_due_ = true;
  fluid_current_ = false;
  injected_ += static_cast<long>(accepted.size());
  if (!pending.empty()) {
    unplaced_ += static_cast<long>(pending.size());
    double vol = 0;
    for (size_t k : accepted) vol += 4.0 / 3.0 * std::numbers::pi * std::pow(cands[k].radius, 3);
    const double region = std::max(hi.x - lo.x, 0.0) * std::max(hi.y - lo.y, 0.0) * std::max(hi.z - lo.z, 0.0);
    char msg[512];
    std::snprintf(msg, sizeof msg,
                  "injector '%s' at t = %.6g s: only %zu of %zu particles fit without overlap after %d attempts "
                  "each (solid fraction reached %.3f of a %.4g m3 region; random loose packing stops near 0.55-0.6)",
                  sp.name.c_str(), t_, accepted.size(), cands.size(), sp.max_attempts,
                  region > 0 ? vol / region : 0.0, region);
    if (inj.must_fit_all()) throw ConfigError(msg);
    if (part_.rank == 0) std::fprintf(stderr, "warning: %s\n", msg);
  }
  return accepted.size();
}

void DemSystem::add_particle(double radius, int material, const Vec3& x, const Vec3& v, const Vec3& w) {
  const int64_t pid = next_id_++;
  r_max_ = std::max(r_max_, radius);
  if (part_.owns(x)) {
    detach_lists();
    const size_t i = p_.add(pid, radius, s_.materials[static_cast<size_t>(material)].density, x, v, t_, material);
    p_.omega[i] = w;
  }
  ++injected_;
  rebuild_due_ = true;  // on every rank (collective at the next step)
  forces_valid_ = false;
}

void DemSystem::detach_lists() {
  // Ghosts follow the locals in the store, so a new local particle needs them gone; the contact
  // history is saved to records first and restored at the next build.
  if (lists_valid_) history_.take(p_, pairs_, wall_list_);
  p_.drop_ghosts();
  lists_valid_ = false;
}

void DemSystem::remove_escaped() {
  long gone = 0, through_wall = 0;
  size_t kept = 0;
  const bool periodic[3] = {part_.periodic_x, false, part_.periodic_z};
  for (size_t i = 0; i < p_.n_local; ++i) {
    Vec3& x = p_.pos[i];
    // Across a periodic face a particle comes back on the other side (it moved less than the
    // skin since the last build, so one period at most).
    for (int k = 0; k < 3; ++k)
      if (periodic[k] && std::isfinite(x[k])) {
        const double period = s_.box_hi[k] - s_.box_lo[k];
        if (x[k] < s_.box_lo[k]) x[k] += period;
        else if (x[k] >= s_.box_hi[k]) x[k] -= period;
      }
    bool out = false, wall = false;
    int face = -1;
    for (int k = 0; k < 3; ++k) {
      if (x[k] < s_.box_lo[k] || x[k] > s_.box_hi[k] || !std::isfinite(x[k])) {
        out = true;
        const int f = 2 * k + (x[k] > s_.box_hi[k] ? 1 : 0);
        if (face < 0) face = f;
        wall = wall || s_.face_is_wall[static_cast<size_t>(f)];
      }
    }
    if (out) {
      ++gone;
      if (wall) ++through_wall;
      ++removed_by_face_[static_cast<size_t>(face < 0 ? 0 : face)];
      removed_mass_ += p_.mass(i);
      if (const int b = size_bin(i); b >= 0) removed_by_bin_[size_t(b)] += p_.mass(i);
      continue;
    }
    if (kept != i) p_.copy(kept, i);
    ++kept;
  }
  p_.n_local = kept;
  p_.resize(kept);
  removed_ += gone;
  if (through_wall > 0)
    std::fprintf(stderr,
                 "warning: rank %d: %ld particle(s) passed through a wall by t = %.6g s (removed); the DEM step "
                 "dt = %.3g s is probably too large for the impact speeds (see docs/dem.md, time step)\n",
                 part_.rank, through_wall, t_, s_.dt);
}

void DemSystem::rebuild() {
  fluid_current_ = false;  // the particles are renumbered
  if (lists_valid_) history_.take(p_, pairs_, wall_list_);
  lists_valid_ = false;
  p_.drop_ghosts();
  records_.items.clear();
  records_.items.swap(restart_records_.items);
  if (part_.size > 1) history_.collect_leaving(p_, part_, records_);
  remove_escaped();
  migrate(p_, records_, part_);
  const double cutoff = 2 * r_max_ + s_.skin;
  // The grid spans the local particles grown by the cut-off (which holds every ghost that can
  // touch them; others are clamped into border cells), so a few particles in a large box do not
  // allocate a huge empty grid; at most ~8 cells a particle.
  Vec3 lo{part_.x_lo, s_.box_lo.y, part_.z_lo}, hi{part_.x_hi, s_.box_hi.y, part_.z_hi};
  if (p_.n_local > 0) {
    lo = hi = p_.pos[0];
    for (size_t i = 0; i < p_.n_local; ++i)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], p_.pos[i][k]);
        hi[k] = std::max(hi[k], p_.pos[i][k]);
      }
  }
  for (int k = 0; k < 3; ++k) {
    lo[k] -= cutoff;
    hi[k] += cutoff;
  }
  double h = cutoff;
  const double max_cells = 8.0 * static_cast<double>(p_.n_local) + 1000;
  while ((hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z) / (h * h * h) > max_cells) h *= 1.26;
  grid_ = make_cell_grid(lo, hi, h);
  p_.permute_local(cell_order(grid_, p_));
  exchange_ghosts(p_, part_, cutoff, ghosts_);
  bins_.build(grid_, p_, p_.n_total());
  build_pair_list(grid_, bins_, p_, s_.skin, pairs_);
  if (!s_.particle_contacts) {  // particles meet walls only (one- and two-way coupling)
    pairs_.offset.assign(p_.n_local + 1, 0);
    pairs_.partner.clear();
    pairs_.history.clear();
    pairs_.touching.clear();
  }
  build_wall_list(walls_, p_, s_.skin, wall_list_);
  records_.sort();
  history_.restore(p_, pairs_, wall_list_, records_);
  for (size_t i = 0; i < p_.n_total(); ++i) p_.pos_at_build[i] = p_.pos[i];
  lists_valid_ = true;
  rebuild_due_ = false;
  ++rebuilds_;
  if (fluid_hook_) forces_valid_ = false;  // the fluid arrays follow the old order: evaluate anew
}

void DemSystem::forces(double dt, const ExternalForce& ext) {
  stats_ = compute_contact_forces(p_, pairs_, wall_list_, walls_, table_, dt);
  if (ext) ext(p_);
  if (fluid_hook_ && (s_.fluid_every_step || !fluid_current_)) {
    // Inside an advance() with the same particles as its last evaluation the hook may keep entries.
    const bool keep = fluid_current_ && outer_step_ > 0 && fluid_.rate.size() == p_.n_local;
    fluid_current_ = true;
    fluid_.refresh_only = keep;
    fluid_.outer_step = outer_step_;
    if (!keep) {
      fluid_.u_fluid.assign(p_.n_local, Vec3{});
      fluid_.accel.assign(p_.n_local, Vec3{});
      fluid_.rate.assign(p_.n_local, 0.0);
      fluid_.inertia.clear();  // the hook sizes these when it scales, or has coupled forces
      fluid_.coupled.clear();
    }
    fluid_hook_(p_, fluid_);
    if (reaction_hook_ && fluid_.impulse.size() != p_.n_local) fluid_.impulse.assign(p_.n_local, Vec3{});
  }
  forces_valid_ = true;
}

namespace {
// The velocity after a kick of h under acceleration a and relaxation towards uf at `rate`, exact
// for constant a, uf and rate (FluidRelaxation): v + e (uf - v) + (e / rate) a with
// e = 1 - exp(-rate h); the plain kick v + h a without drag. Below rate h = 1e-3, e / (rate h) by
// its series to the fifth order (the next term is (rate h)^5 / 720 < 2e-18: exact to round-off),
// which needs neither exp nor a division.
inline Vec3 relaxed_kick(const Vec3& v, const Vec3& a, const Vec3& uf, double rate, double h) {
  if (rate <= 0) return v + h * a;
  const double x = rate * h;
  double e, e_over_rate;
  if (x < 1e-3) {
    const double q = 1.0 - 0.5 * x * (1.0 - x / 3.0 * (1.0 - 0.25 * x * (1.0 - 0.2 * x)));  // e / x
    e = x * q;
    e_over_rate = h * q;
  } else {
    e = -std::expm1(-x);
    e_over_rate = e / rate;
  }
  return v + e * (uf - v) + e_over_rate * a;
}
}  // namespace

void DemSystem::hand_over_impulses() {
  if (!reaction_hook_ || fluid_.impulse.empty()) return;
  // The kicks gather the impulse per unit mass (v_after - v_before - h a): times the mass here.
  for (size_t i = 0; i < p_.n_local; ++i) fluid_.impulse[i] = p_.mass(i) * fluid_.impulse[i];
  reaction_hook_(p_, fluid_.impulse);
  std::fill(fluid_.impulse.begin(), fluid_.impulse.end(), Vec3{});
}

// The kick (and with drift, the drift) where some particles are held in place: they keep zero
// velocity and spin, and the water's drag on them, m (rate / inertia) u_f per unit time, is
// their impulse (two-way coupling). A separate loop, so that cases without fixed particles keep
// the fast ones below.
double DemSystem::kick_with_fixed(double h, double dt, bool drift) {
  const Vec3 g = s_.gravity;
  double moved2 = 0;
  const bool fluid = static_cast<bool>(fluid_hook_);
  const bool react = fluid && !fluid_.impulse.empty(), scaled = fluid && !fluid_.inertia.empty();
  const bool coupled = fluid && !fluid_.coupled.empty();
  for (size_t i = 0; i < p_.n_local; ++i) {
    const double inertia = scaled ? fluid_.inertia[i] : 1.0;
    const Vec3 b = coupled ? fluid_.coupled[i] : Vec3{};
    if (fixed_material_[static_cast<size_t>(p_.material[i])]) {
      p_.vel[i] = Vec3{};
      p_.omega[i] = Vec3{};
      if (react) fluid_.impulse[i] += h * ((fluid_.rate[i] / inertia) * fluid_.u_fluid[i] + b);
      continue;
    }
    const Vec3 a = p_.inv_mass[i] * p_.force[i] + g + (fluid ? fluid_.accel[i] : Vec3{});
    const Vec3 v0 = p_.vel[i];
    p_.vel[i] = fluid ? relaxed_kick(v0, inertia * (a + b), fluid_.u_fluid[i], fluid_.rate[i], h) : v0 + h * a;
    if (react) fluid_.impulse[i] += p_.vel[i] - v0 - h * a;
    p_.omega[i] += (h * p_.inv_inertia[i]) * p_.torque[i];
    if (drift) {
      p_.pos[i] += dt * p_.vel[i];
      moved2 = std::max(moved2, norm2(p_.pos[i] - p_.pos_at_build[i]));
    }
  }
  return moved2;
}

void DemSystem::kick(double h) {
  const Vec3 g = s_.gravity;
  if (has_fixed_) {
    kick_with_fixed(h, 0.0, false);
    return;
  }
  if (fluid_hook_) {
    const bool react = !fluid_.impulse.empty(), scaled = !fluid_.inertia.empty(), coupled = !fluid_.coupled.empty();
    for (size_t i = 0; i < p_.n_local; ++i) {
      const Vec3 a = p_.inv_mass[i] * p_.force[i] + g + fluid_.accel[i];
      const Vec3 v0 = p_.vel[i];
      const double inertia = scaled ? fluid_.inertia[i] : 1.0;
      const Vec3 b = coupled ? fluid_.coupled[i] : Vec3{};
      p_.vel[i] = relaxed_kick(v0, inertia * (a + b), fluid_.u_fluid[i], fluid_.rate[i], h);
      if (react) fluid_.impulse[i] += p_.vel[i] - v0 - h * a;
      p_.omega[i] += (h * p_.inv_inertia[i]) * p_.torque[i];
    }
    return;
  }
  for (size_t i = 0; i < p_.n_local; ++i) {
    p_.vel[i] += h * (p_.inv_mass[i] * p_.force[i] + g);
    p_.omega[i] += (h * p_.inv_inertia[i]) * p_.torque[i];
  }
}

void DemSystem::initialize(const ExternalForce& ext) {
  for (auto& inj : injectors_) {
    auto c = inj.due(t_, t_);
    if (!c.empty()) insert(inj, c);
  }
  rebuild();
  forces(0.0, ext);  // a re-evaluation: the tangential history does not advance
}

void DemSystem::ensure_forces(const ExternalForce& ext) {
  if (!lists_valid_ || rebuild_due_) rebuild();
  if (!forces_valid_) {
    if (part_.exchanges()) update_ghosts(p_, part_, ghosts_);
    forces(0.0, ext);  // a re-evaluation at the same state: the history does not advance
  }
}

double DemSystem::kick_drift(double h, double dt) {
  // Kick and drift in one pass over memory (the loop is bandwidth bound).
  if (has_fixed_) return kick_with_fixed(h, dt, true);
  const Vec3 g = s_.gravity;
  double moved2 = 0;
  if (fluid_hook_) {
    const bool react = !fluid_.impulse.empty(), scaled = !fluid_.inertia.empty(), coupled = !fluid_.coupled.empty();
    for (size_t i = 0; i < p_.n_local; ++i) {
      const Vec3 a = p_.inv_mass[i] * p_.force[i] + g + fluid_.accel[i];
      const Vec3 v0 = p_.vel[i];
      const double inertia = scaled ? fluid_.inertia[i] : 1.0;
      const Vec3 b = coupled ? fluid_.coupled[i] : Vec3{};
      p_.vel[i] = relaxed_kick(v0, inertia * (a + b), fluid_.u_fluid[i], fluid_.rate[i], h);
      if (react) fluid_.impulse[i] += p_.vel[i] - v0 - h * a;
      p_.omega[i] += (h * p_.inv_inertia[i]) * p_.torque[i];
      p_.pos[i] += dt * p_.vel[i];
      moved2 = std::max(moved2, norm2(p_.pos[i] - p_.pos_at_build[i]));
    }
    return moved2;
  }
  for (size_t i = 0; i < p_.n_local; ++i) {
    p_.vel[i] += h * (p_.inv_mass[i] * p_.force[i] + g);
    p_.omega[i] += (h * p_.inv_inertia[i]) * p_.torque[i];
    p_.pos[i] += dt * p_.vel[i];
    moved2 = std::max(moved2, norm2(p_.pos[i] - p_.pos_at_build[i]));
  }
  return moved2;
}

void DemSystem::finish_step(double dt, double moved2, const ExternalForce& ext) {
  t_ += dt;
  ++steps_;
  if (part_.size > 1) MPI_Allreduce(MPI_IN_PLACE, &moved2, 1, MPI_DOUBLE, MPI_MAX, part_.comm);
  // Every rank injects the same particles (rebuild_due_ agrees), only owners add them.
  std::vector<std::vector<Candidate>> due;
  bool injecting = false;
  for (auto& inj : injectors_) {
    due.push_back(inj.due(t_ - s_.dt, t_));
    injecting = injecting || !due.back().empty();
  }
  const bool build = injecting || rebuild_due_ || moved2 > 0.25 * s_.skin * s_.skin;
  // The impulses gathered since the last hand-over go to the water before an insertion or a
  // build changes the particles' order; between those they add up over the sub-steps.
  if (build) hand_over_impulses();
  for (size_t k = 0; k < injectors_.size(); ++k)
    if (!due[k].empty()) insert(injectors_[k], due[k]);
  if (build) rebuild();
  else if (part_.exchanges()) update_ghosts(p_, part_, ghosts_);
  forces(dt, ext);
}

void DemSystem::step(double dt, const ExternalForce& ext) { advance_steps(1, dt, ext); }

void DemSystem::advance_steps(long n, double dt, const ExternalForce& ext) {
  if (n <= 0) return;
  ensure_forces(ext);
  // The impulses are not in a checkpoint (the hand-over at the end of an advance leaves them
  // zero): sized here, so that the first kick after a restart is gathered too.
  if (reaction_hook_ && fluid_.impulse.size() != p_.n_local) fluid_.impulse.assign(p_.n_local, Vec3{});
  // Velocity Verlet: half kick, drift, forces, half kick. The closing half kick of a step and
  // the opening half kick of the next use the same forces, so inside a run of steps they are one
  // kick of dt (one pass less over memory). Euler: whole kick before the drift, none after.
  const bool verlet = s_.integrator == Integrator::velocity_verlet;
  const double h_open = verlet ? 0.5 * dt : dt, h_close = verlet ? 0.5 * dt : 0.0;
  double moved2 = kick_drift(h_open, dt);
  for (long k = 0; k < n; ++k) {
    finish_step(dt, moved2, ext);
    if (k + 1 < n) moved2 = kick_drift(h_open + h_close, dt);
  }
  if (h_close > 0) kick(h_close);
  hand_over_impulses();
}

void DemSystem::advance(double dt_outer, const ExternalForce& ext) {
  const long n = std::max(1L, static_cast<long>(std::ceil(dt_outer / s_.dt - 1e-9)));
  const double h = dt_outer / static_cast<double>(n);
  fluid_current_ = false;  // a new outer step: the water has moved on
  outer_step_ = dt_outer;
  advance_steps(n, h, ext);
  outer_step_ = 0;
}

void DemSystem::set_size_bins(std::vector<double> edges) {
  bin_edges_ = std::move(edges);
  const size_t n = bin_edges_.size() > 1 ? bin_edges_.size() - 1 : 0;
  injected_by_bin_.assign(n, 0.0);
  removed_by_bin_.assign(n, 0.0);
}

int DemSystem::size_bin(size_t i) const {
  if (bin_edges_.size() < 2) return -1;
  const double d = p_.real_diameter(i);
  if (d < bin_edges_.front() || d > bin_edges_.back()) return -1;
  const auto it = std::upper_bound(bin_edges_.begin(), bin_edges_.end(), d);
  return std::min(int(it - bin_edges_.begin()) - 1, int(bin_edges_.size()) - 2);
}

std::vector<uint8_t> DemSystem::in_contact() const {
  std::vector<uint8_t> c(p_.n_local, 0);
  for (size_t a = 0; a + 1 < pairs_.offset.size() && a < p_.n_local; ++a)
    for (uint32_t e = pairs_.offset[a]; e < pairs_.offset[a + 1]; ++e)
      if (pairs_.touching[e]) {
        c[a] = 1;
        if (pairs_.partner[e] < p_.n_local) c[pairs_.partner[e]] = 1;
      }
  for (size_t e = 0; e < wall_list_.size(); ++e) {
    const uint32_t i = wall_list_.particle[e];
    const PlaneWall& w = walls_[wall_list_.wall[e]];
    if (i < p_.n_local && w.distance(p_.pos[i]) < p_.radius[i] && w.covers(p_.pos[i], 0.0)) c[i] = 1;
  }
  return c;
}

DemTotals DemSystem::totals() const {
  // count, kinetic, rotational, potential energy, contacts, wall contacts, removed, removed mass,
  // removed per face (6), mass, momentum (3)
  double v[18] = {static_cast<double>(p_.n_local), 0, 0, 0, static_cast<double>(stats_.particle_contacts),
                  static_cast<double>(stats_.wall_contacts), static_cast<double>(removed_), removed_mass_};
  for (size_t f = 0; f < 6; ++f) v[8 + f] = static_cast<double>(removed_by_face_[f]);
  for (size_t i = 0; i < p_.n_local; ++i) {
    const double m = p_.mass(i);
    v[1] += 0.5 * m * norm2(p_.vel[i]);
    v[2] += 0.5 * p_.inertia(i) * norm2(p_.omega[i]);
    v[3] -= m * dot(s_.gravity, p_.pos[i] - s_.box_lo);
    v[14] += m;
    for (int k = 0; k < 3; ++k) v[15 + k] += m * p_.vel[i][k];
  }
  double mx = stats_.max_overlap_ratio;
  if (part_.size > 1) {
    MPI_Allreduce(MPI_IN_PLACE, v, 18, MPI_DOUBLE, MPI_SUM, part_.comm);
    MPI_Allreduce(MPI_IN_PLACE, &mx, 1, MPI_DOUBLE, MPI_MAX, part_.comm);
  }
  DemTotals t;
  t.particles = std::lround(v[0]);
  t.kinetic_energy = v[1];
  t.rotational_energy = v[2];
  t.potential_energy = v[3];
  t.contacts = std::lround(v[4]);
  t.wall_contacts = std::lround(v[5]);
  t.removed = std::lround(v[6]);
  t.removed_mass = v[7];
  for (size_t f = 0; f < 6; ++f) t.removed_by_face[f] = std::lround(v[8 + f]);
  t.mass = v[14];
  for (int k = 0; k < 3; ++k) t.mean_velocity[k] = v[14] > 0 ? v[15 + k] / v[14] : 0.0;
  t.max_overlap_ratio = mx;
  t.injected = injected_;
  t.unplaced = unplaced_;
  t.rebuilds = rebuilds_;
  return t;
}

DemMemory DemSystem::memory() const {
  double v[4] = {static_cast<double>(p_.n_local), static_cast<double>(p_.n_total() * p_.bytes_per_particle()),
                 static_cast<double>(pairs_.offset.capacity() * 4 + pairs_.partner.capacity() * 4 +
                                     wall_list_.particle.capacity() * 6 + bins_.start.capacity() * 4 +
                                     bins_.index.capacity() * 4),
                 static_cast<double>((pairs_.history.capacity() + wall_list_.history.capacity()) * sizeof(Vec3) +
                                     records_.items.capacity() * sizeof(ContactRecord))};
  if (part_.size > 1) MPI_Allreduce(MPI_IN_PLACE, v, 4, MPI_DOUBLE, MPI_SUM, part_.comm);
  const double n = std::max(1.0, v[0]);
  return {v[1] / n, v[2] / n, v[3] / n};
}

}  // namespace turbid
