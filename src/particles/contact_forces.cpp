#include "particles/contact_forces.hpp"

#include <algorithm>
#include <cmath>

#include "particles/contact/pair_force.hpp"

namespace turbid {

namespace {

// Rolling resistance (constant directional torque, e.g. Ai et al. 2011, Powder Technol. 206:269):
// a torque of magnitude mu_r R* |F_n| against the relative spin w_rel, capped at the torque that
// stops w_rel within the step, I* |w_rel| / dt with 1/I* = 1/I_a + 1/I_b (a wall: I_b infinite),
// so that it brakes a rolling sphere to rest instead of reversing its spin every step.
inline Vec3 rolling_torque(double mu_r, double r_star, double fn, const Vec3& w_rel, double inv_i, double dt) {
  const double w = norm(w_rel);
  if (mu_r <= 0 || w <= 0) return {};
  const double m = std::min(mu_r * r_star * std::fabs(fn), w / (inv_i * dt));
  return (-m / w) * w_rel;
}

template <class N, class T>
ContactStats force_loop(const N& nlaw, const T& tlaw, ParticleStore& p, PairList& pairs, WallList& wl,
                        const std::vector<PlaneWall>& walls, const ContactTable& table, double dt) {
  ContactStats st;
  const size_t nl = p.n_local;
  const bool one_material = table.n_materials == 1;
  const PairCoeffs& c0 = table.coeff(0, 0);
  for (size_t a = 0; a < nl; ++a) {
    const uint32_t e0 = pairs.offset[a], e1 = pairs.offset[a + 1];
    if (e0 == e1) continue;
    const Vec3 xa = p.pos[a], va = p.vel[a], wa = p.omega[a];
    const double ra = p.radius[a], ima = p.inv_mass[a];
    Vec3 fa{}, ta{};
    for (uint32_t e = e0; e < e1; ++e) {
      const uint32_t b = pairs.partner[e];
      const Vec3 d = p.pos[b] - xa;
      const double rb = p.radius[b], rs = ra + rb, d2 = norm2(d);
      if (d2 >= rs * rs) {
        // Contact lost: forget its history. The flag keeps the history array out of the cache
        // for the many list entries that are not touching.
        if (pairs.touching[e]) {
          pairs.history[e] = {};
          pairs.touching[e] = 0;
        }
        continue;
      }
      pairs.touching[e] = 1;
      const double dist = std::sqrt(d2);
      PairState s;
      s.n = (1.0 / dist) * d;
      s.delta = rs - dist;
      s.r_star = ra * rb / rs;
      s.m_star = 1.0 / (ima + p.inv_mass[b]);
      s.v_rel = va - p.vel[b] + cross(ra * wa + rb * p.omega[b], s.n);
      s.dt = dt;
      const PairCoeffs& c = one_material ? c0 : table.coeff(p.material[a], p.material[b]);
      Vec3 ft;
      const Vec3 f = pair_force(nlaw, tlaw, c, s, pairs.history[e], ft);
      fa += f;
      p.force[b] -= f;
      const Vec3 nxft = cross(s.n, ft);
      ta += ra * nxft;
      p.torque[b] += rb * nxft;
      if (c.rolling > 0) {
        const Vec3 mr = rolling_torque(c.rolling, s.r_star, dot(f - ft, s.n), wa - p.omega[b],
                                       p.inv_inertia[a] + p.inv_inertia[b], dt);
        ta += mr;
        p.torque[b] -= mr;
      }
      if (b < nl || p.id[a] < p.id[b]) {  // a ghost pair is counted by one of its two ranks
        ++st.particle_contacts;
        st.max_overlap_ratio = std::max(st.max_overlap_ratio, s.delta / std::min(ra, rb));
      }
    }
    p.force[a] += fa;
    p.torque[a] += ta;
  }
  for (size_t e = 0; e < wl.size(); ++e) {
    const uint32_t i = wl.particle[e];
    const PlaneWall& w = walls[wl.wall[e]];
    double dist = w.distance(p.pos[i]);
    Vec3 nw = w.normal;
    if (w.bounded && dist < 0) {
      dist = -dist;
      nw = -nw;
    }
    const double r = p.radius[i];
    if (dist >= r || !w.covers(p.pos[i], 0.0)) {
      wl.history[e] = {};
      continue;
    }
    PairState s;
    s.n = -nw;  // from the particle to the wall
    s.delta = r - dist;
    s.r_star = r;
    s.m_star = p.mass(i);
    s.v_rel = p.vel[i] + cross(r * p.omega[i], s.n);
    s.dt = dt;
    Vec3 ft;
    const PairCoeffs& cw = table.wall(p.material[i]);
    const Vec3 f = pair_force(nlaw, tlaw, cw, s, wl.history[e], ft);
    p.force[i] += f;
    p.torque[i] += r * cross(s.n, ft);
    if (cw.rolling > 0) p.torque[i] += rolling_torque(cw.rolling, r, dot(f - ft, s.n), p.omega[i], p.inv_inertia[i], dt);
    ++st.wall_contacts;
    st.max_overlap_ratio = std::max(st.max_overlap_ratio, s.delta / r);
  }
  return st;
}

}  // namespace

ContactStats compute_contact_forces(ParticleStore& p, PairList& pairs, WallList& wl,
                                    const std::vector<PlaneWall>& walls, const ContactTable& table, double dt) {
  std::fill(p.force.begin(), p.force.end(), Vec3{});
  std::fill(p.torque.begin(), p.torque.end(), Vec3{});
  return std::visit(
      [&](const auto& nlaw, const auto& tlaw) { return force_loop(nlaw, tlaw, p, pairs, wl, walls, table, dt); },
      table.model.normal, table.model.tangential);
}

}  // namespace turbid
