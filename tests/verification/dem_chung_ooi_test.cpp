// Chung & Ooi (2011), "Benchmark tests for verifying discrete element modelling codes at
// particle impact level", Granular Matter 13:643-656, tests 1-4, against the analytic solutions:
//   Hertz (Johnson 1985, ch. 11): delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5),
//   F_max = 4/3 E* sqrt(R*) delta_max^1.5, t_c = 2.9432 delta_max / v   (time_step.hpp);
//   restitution: the rebound speed ratio equals the requested e;
//   oblique impact in gross sliding (Maw, Barber & Fawcett 1976, large incidence): tangential
//   impulse = mu x normal impulse, so v_t' = v_t - mu (1 + e) v_n and w' = 5 mu (1 + e) v_n / (2 R).
// Tolerances sit at 2-10x the error the code achieves (measured values beside each check), so a
// wrong factor in E*, R* or m* (>= 10 %) fails by orders of magnitude, and so does a
// discretisation that loses accuracy (dt = t_c/1000: Verlet's peak error is ~1e-6).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem_test_util.hpp"
#include "particles/time_step.hpp"

namespace turbid {
namespace {

using namespace demtest;

struct ImpactResult {
  double peak_force = 0, peak_overlap = 0, duration = 0;
  Vec3 v_after, w_after;
};

// Two equal spheres approaching head-on at +-v (test 1), or one sphere against a wall (wall =
// true) at speed v and angle theta from the wall normal (tests 2-4).
ImpactResult impact(const Material& m, double r, double v, bool wall, double e, double mu, double theta = 0,
                    bool rigid_wall = true, DampingLaw damping = RestitutionDamping{}) {
  DemSettings s = free_space(10 * r + 1);
  s.materials = {m};
  s.wall_material = m;
  s.wall_material.rigid = rigid_wall;
  s.particle_props = s.wall_props = {e, mu};
  s.model.damping = e < 1 ? damping : DampingLaw{NoDamping{}};
  s.model.tangential = mu > 0 ? TangentialLaw{MindlinTangential{}} : TangentialLaw{NoTangential{}};
  s.skin = 0.05 * r;
  if (wall) s.face_is_wall[2] = true;  // floor y = box_lo.y
  const double ms = wall ? sphere_mass(r, m.density) : 0.5 * sphere_mass(r, m.density);
  const double rs = wall ? r : 0.5 * r;
  const Material wm = s.wall_material;
  const double es = wall ? effective_modulus(m, wm) : effective_modulus(m, m);
  const double vrel = wall ? v : 2 * v;
  const double tc = hertz_contact_time(ms, rs, es, vrel * std::cos(theta));
  s.dt = tc / 1000;
  DemSystem dem(MPI_COMM_SELF, s);
  const double gap = 1e-4 * r;
  if (wall) {
    const double y = s.box_lo.y + r + gap;
    dem.add_particle(r, 0, {0, y, 0}, {v * std::sin(theta), -v * std::cos(theta), 0});
  } else {
    dem.add_particle(r, 0, {-r - gap, 0, 0}, {v, 0, 0});
    dem.add_particle(r, 0, {r + gap, 0, 0}, {-v, 0, 0});
  }
  dem.initialize();
  ImpactResult out;
  bool started = false;
  double t_start = 0;
  for (int n = 0; n < 4000; ++n) {
    dem.step(s.dt);
    const ParticleStore& p = dem.particles();
    const size_t a = index_of(p, 0);
    double delta;
    if (wall) {
      delta = r - (p.pos[a].y - s.box_lo.y);
    } else {
      const size_t b = index_of(p, 1);
      delta = 2 * r - norm(p.pos[b] - p.pos[a]);
    }
    if (delta > 0) {
      if (!started) t_start = dem.time() - s.dt * delta / (delta + 1e-300) * 0.5;
      started = true;
      out.peak_overlap = std::max(out.peak_overlap, delta);
      out.peak_force = std::max(out.peak_force, wall ? std::fabs(p.force[a].y) : std::fabs(p.force[a].x));
    } else if (started) {
      out.duration = dem.time() - t_start;
      out.v_after = p.vel[a];
      out.w_after = p.omega[a];
      break;
    }
  }
  return out;
}

void expect_hertz(const ImpactResult& r, double ms, double rs, double es, double v) {
  // Peak overlap and force: achieved |error| <= 1.2e-6 (tests 1, 2); 1e-5 leaves 8x.
  EXPECT_NEAR(r.peak_overlap / hertz_max_overlap(ms, rs, es, v), 1.0, 1e-5);
  EXPECT_NEAR(r.peak_force / hertz_max_force(ms, rs, es, v), 1.0, 1e-5);
  // Duration: achieved +5.0e-4 in every case, half a step (dt = t_c/1000) from how the start is
  // dated; 2e-3 (4x) allows the exit crossing to land one step later.
  EXPECT_NEAR(r.duration / hertz_contact_time(ms, rs, es, v), 1.0, 2e-3);
}

// Test 1: elastic normal impact of two identical spheres, R = 10 mm, 10 m/s each (glass and
// limestone of Chung & Ooi table 1).
TEST(DemChungOoi, Test1_TwoSpheresNormalElastic) {
  for (const Material& m : {material(48e9, 0.20, 2800), material(20e9, 0.25, 2500)}) {
    const double r = 0.010, v = 10;
    const ImpactResult res = impact(m, r, v, false, 1.0, 0.0);
    expect_hertz(res, 0.5 * sphere_mass(r, m.density), 0.5 * r, effective_modulus(m, m), 2 * v);
  }
}

// Test 2: elastic normal impact of a sphere on a rigid wall, R = 0.1 m, v = 0.2 m/s (Al and Mg
// alloys).
TEST(DemChungOoi, Test2_SphereWallNormalElastic) {
  for (const Material& m : {material(70e9, 0.30, 2699), material(40e9, 0.35, 1800)}) {
    const double r = 0.10, v = 0.2;
    Material w = m;
    w.rigid = true;
    const ImpactResult res = impact(m, r, v, true, 1.0, 0.0);
    expect_hertz(res, sphere_mass(r, m.density), r, effective_modulus(m, w), v);
  }
}

// Test 3: normal impact on a wall with damping: restitution achieved vs requested, e = 0.2..1,
// R = 2.5 mm, v = 3.9 m/s (Al2O3 and cast iron). The calibrated damping must give e to the time
// discretisation error, which grows with the damping: achieved -1.3e-3 (e = 0.2), -4.2e-4 (0.4),
// -1.6e-4 (0.6), -5.4e-5 (0.8), 2e-8 (1.0), i.e. ~(1.5-2)e-3 (1 - e)^2; the tolerance
// 4e-3 (1 - e)^2 + 1e-7 is 2-4x that at every e. The closed-form Tsuji alpha agrees with the
// calibrated one: the dimensionless rebound it gives is e to 1.1e-6 (e = 0.1-0.95; 5e-6 absolute
// is 4x), and a DEM impact with the "tsuji" law meets the same tolerance as "restitution".
TEST(DemChungOoi, Test3_RestitutionAgainstDamping) {
  for (const Material& m : {material(380e9, 0.23, 4000), material(100e9, 0.25, 7000)}) {
    for (double e : {0.2, 0.4, 0.6, 0.8, 1.0}) {
      const ImpactResult res = impact(m, 2.5e-3, 3.9, true, e, 0.0, 0.0, false);
      const double achieved = res.v_after.y / 3.9;
      const double tol = 4e-3 * (1 - e) * (1 - e) + 1e-7;
      EXPECT_NEAR(achieved / e, 1.0, tol) << "requested e = " << e << ", E = " << m.youngs_modulus;
      const ImpactResult ts = impact(m, 2.5e-3, 3.9, true, e, 0.0, 0.0, false, TsujiDamping{});
      EXPECT_NEAR(ts.v_after.y / 3.9 / e, 1.0, tol) << "tsuji, requested e = " << e;
    }
  }
  for (double e : {0.1, 0.2, 0.5, 0.8, 0.95}) {
    const double et = hertz_restitution_for_alpha(tsuji_alpha(e));
    std::printf("tsuji closed form: requested e = %.2f gives e = %.7f\n", e, et);
    EXPECT_NEAR(et, e, 5e-6) << "requested e = " << e;
  }
}

// Test 4: oblique impact, Al2O3 sphere R = 2.5 mm at 3.9 m/s, mu = 0.092, e = 0.98, on a
// wall of the same material. Above the gross-sliding threshold tan(theta) > 3.5 mu (1 + e)
// (~35 deg) the rebound is analytic (see top). Below it the contact sticks (Maw et al. 1976);
// there the checks are the exact invariants below.
TEST(DemChungOoi, Test4_ObliqueImpact) {
  const Material m = material(380e9, 0.23, 4000);
  const double r = 2.5e-3, v = 3.9, mu = 0.092, e = 0.98;
  for (double deg : {50.0, 60.0, 70.0, 80.0}) {
    const double th = deg * std::numbers::pi / 180;
    const ImpactResult res = impact(m, r, v, true, e, mu, th, false);
    const double vn = v * std::cos(th), vt = v * std::sin(th);
    const double vt_expected = vt - mu * (1 + e) * vn;
    const double w_expected = 5 * mu * (1 + e) * vn / (2 * r);
    // Achieved: v_t 1.5e-6, v_n 9.3e-7 (1e-5: 7x); the spin 6.8e-6 (50 deg) to 4.2e-5 (80 deg),
    // growing with the sliding time (1e-4: 2.4x).
    EXPECT_NEAR(res.v_after.x / vt_expected, 1.0, 1e-5) << deg << " deg";
    // Spin about -z for motion along +x over a floor (contact point below the centre).
    EXPECT_NEAR(-res.w_after.z / w_expected, 1.0, 1e-4) << deg << " deg";
    EXPECT_NEAR(res.v_after.y / (e * vn), 1.0, 1e-5) << deg << " deg";
  }
  // Stick regime: the problem is linear in the tangential velocity below the Coulomb limit, so
  // the contact-point tangential restitution must not depend on the angle there (1 vs 2 deg:
  // achieved 1.15e-4, 5e-4 is 4x; a history that is not carried or rotated correctly breaks
  // this), and the rebound cannot gain energy.
  double et[2] = {0, 0};
  int k = 0;
  for (double deg : {1.0, 2.0}) {
    const double th = deg * std::numbers::pi / 180;
    const ImpactResult res = impact(m, r, v, true, e, mu, th, false);
    const double vt = v * std::sin(th);
    et[k++] = (res.v_after.x + r * res.w_after.z) / vt;  // contact point: v + w x (-R e_y)
    const double mass = sphere_mass(r, m.density), inertia = sphere_inertia(r, m.density);
    const double ke_after = 0.5 * mass * norm2(res.v_after) + 0.5 * inertia * norm2(res.w_after);
    EXPECT_LE(ke_after, 0.5 * mass * v * v);
  }
  EXPECT_NEAR(et[0] / et[1], 1.0, 5e-4);
  std::printf("contact-point tangential restitution in the stick regime: %.4f\n", et[0]);
  // Angular momentum about the contact point on the floor is conserved by any contact force
  // acting there: I w_z - m R v_x = -m R v_x0, to round-off once the contact is over (delta = 0
  // before and after): achieved <= 2.2e-15; 1e-13 (45x: round-off summed over ~1000 steps, which
  // another compiler's FMA contraction may change).
  for (double deg : {1.0, 30.0, 60.0}) {
    const double th = deg * std::numbers::pi / 180;
    const ImpactResult res = impact(m, r, v, true, e, mu, th, false);
    const double mass = sphere_mass(r, m.density), inertia = sphere_inertia(r, m.density);
    const double l0 = -mass * r * v * std::sin(th);
    EXPECT_NEAR((inertia * res.w_after.z - mass * r * res.v_after.x) / l0, 1.0, 1e-13) << deg << " deg";
  }
}

}  // namespace
}  // namespace turbid
