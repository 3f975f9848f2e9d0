#include "particles/dem_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "core/config_reader.hpp"
#include "particles/time_step.hpp"

namespace turbid {

namespace {

Vec3 vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

// A particle material (defaults: E = 5 MPa, nu = 0.45), or the walls' (like_particles: the
// first particle material's E and nu by default, so that a wall is as stiff as what hits it).
Material read_material(TableReader t, bool wall, const Material* like_particles = nullptr) {
  Material m;
  if (!wall) m.name = t.text("name", "default");
  if (!wall) m.density = t.real("density", 2650, Range::positive());
  m.youngs_modulus = t.real("youngs_modulus", like_particles ? like_particles->youngs_modulus : 5e6, Range::positive());
  m.poisson_ratio = t.real("poisson_ratio", like_particles ? like_particles->poisson_ratio : 0.45, {-1.0, 0.5, true, true});
  if (wall) m.rigid = t.boolean("rigid", false);
  if (!wall) m.fixed = t.boolean("fixed", false);
  t.finish();
  return m;
}

SizeDistribution read_size(TableReader& t) {
  const std::string kind = t.choice("distribution", "fixed", {"fixed", "uniform", "normal", "rosin_rammler"});
  if (kind == "fixed") return FixedSize{t.real("diameter", 2e-3, Range::positive())};
  const double d_min = t.real("d_min", kind == "rosin_rammler" ? 12e-6 : 1e-3, Range::positive());
  const double d_max = t.real("d_max", kind == "rosin_rammler" ? 200e-6 : 2e-3, Range::positive());
  if (!(d_max > d_min)) t.fail("d_max", "must be larger than d_min = " + std::to_string(d_min));
  if (kind == "uniform") return UniformSize{d_min, d_max};
  if (kind == "normal") {
    NormalSize n{t.real("mean", 0.5 * (d_min + d_max), Range::positive()),
                 t.real("std", 0.1 * (d_max - d_min), Range::positive()), d_min, d_max};
    if (n.mean < d_min || n.mean > d_max) t.fail("mean", "must lie in [d_min, d_max]");
    return n;
  }
  const double d63 = t.real("d63", 0.5 * (d_min + d_max), Range::positive()), spread = t.real("spread", 2.0, Range::positive());
  return make_rosin_rammler(d63, spread, d_min, d_max, t.choice("basis", "number", {"number", "mass"}) == "mass");
}

}  // namespace

void read_dem_models(TableReader& d, DemCase& c) {
  DemSettings& s = c.settings;
  s.integrator = d.choice("integrator", "verlet", {"verlet", "euler"}) == "verlet" ? Integrator::velocity_verlet
                                                                                 : Integrator::euler;
  const double skin = d.real("skin", 0.0, Range::nonnegative());
  c.impact_velocity = d.real("impact_velocity", 0.0, Range::nonnegative());

  // Materials: an array of tables, one default entry when absent.
  if (!d.has("materials")) {
    toml::array a;
    a.push_back(toml::table{});
    d.raw().insert("materials", a);
  }
  s.materials.clear();
  for (auto& m : d.tables("materials")) s.materials.push_back(read_material(m, false));
  s.wall_material = read_material(d.table("wall_material"), true, &s.materials.front());

  {
    TableReader t = d.table("contact");
    const std::string nl = t.choice("normal", "hertz", {"hertz", "linear"});
    const std::string tl = t.choice("tangential", "mindlin", {"mindlin", "linear", "none"});
    const std::string dl = t.choice("damping", "restitution", {"restitution", "tsuji", "critical", "none"});
    const double k_n = t.real("linear_stiffness", 1e3, Range::positive());
    const double ratio = t.real("tangential_ratio", 2.0 / 7.0, Range::positive());
    const double dr = t.real("damping_ratio", 1.0, Range::nonnegative());
    s.particle_props.restitution = t.real("restitution", 0.5, {0.0, 1.0, true, false});
    s.particle_props.friction = t.real("friction", 0.5, Range::nonnegative());
    s.wall_props.restitution = t.real("wall_restitution", s.particle_props.restitution, {0.0, 1.0, true, false});
    s.wall_props.friction = t.real("wall_friction", s.particle_props.friction, Range::nonnegative());
    s.particle_props.rolling = t.real("rolling_friction", 0.0, Range::closed(0.0, 1.0));
    s.wall_props.rolling = t.real("wall_rolling_friction", s.particle_props.rolling, Range::closed(0.0, 1.0));
    t.finish();
    if (nl == "hertz") s.model.normal = HertzNormal{};
    else s.model.normal = LinearNormal{k_n};
    if (tl == "mindlin") s.model.tangential = MindlinTangential{};
    else if (tl == "linear") s.model.tangential = LinearTangential{ratio};
    else s.model.tangential = NoTangential{};
    if (dl == "restitution") s.model.damping = RestitutionDamping{};
    else if (dl == "tsuji") s.model.damping = TsujiDamping{};
    else if (dl == "critical") s.model.damping = CriticalDamping{dr};
    else s.model.damping = NoDamping{};
  }

  int wn = 0;
  for (auto& w : d.tables("walls")) {
    const Vec3 ctr = vec3(w.reals("center", {0, 0, 0}, 3));
    const Vec3 nrm = vec3(w.reals("normal", {0, 1, 0}, 3));
    if (norm(nrm) == 0) w.fail("normal", "must not be the zero vector");
    const auto half = w.reals("half_size", {0.01, 0.01}, 2, Range::positive());
    s.patches.push_back(wall_patch(ctr, nrm, half[0], half[1], w.text("name", "patch" + std::to_string(wn++))));
    w.finish();
  }

  double d_max_all = 0, d_min_all = std::numeric_limits<double>::infinity(), v_inj = 0;
  int in = 0;
  for (auto& t : d.tables("injection")) {
    InjectorSpec j;
    j.name = t.text("name", "injection" + std::to_string(in++));
    const std::string mode =
        t.choice("mode", "region", {"region", "patch", "inflow"});
    if (mode == "inflow") t.leave_to_others("face");  // min, max, velocity filled from the face's patch
    j.lo = vec3(t.reals("min", {s.box_lo.x, s.box_lo.y, s.box_lo.z}, 3));
    j.hi = vec3(t.reals("max", {s.box_hi.x, s.box_hi.y, s.box_hi.z}, 3));
    int flat = 0;
    for (int k = 0; k < 3; ++k) {
      if (j.hi[k] < j.lo[k]) t.fail("max", "every entry must be >= the matching min entry");
      if (j.lo[k] < s.box_lo[k] || j.hi[k] > s.box_hi[k]) t.fail("min", "the injection region must lie inside the box [box_min, box_max]");
      flat += j.hi[k] == j.lo[k];
    }
    if (mode == "region" && flat > 0) t.fail("max", "a region needs a positive extent in x, y and z (use mode = \"patch\" for a surface)");
    if (mode != "region" && flat != 1) t.fail("max", "a patch needs exactly one direction with min == max");
    j.velocity = vec3(t.reals("velocity", {0, 0, 0}, 3));
    j.inset = mode == "inflow";
    const std::string mat = t.text("material", s.materials.front().name);
    auto it = std::find_if(s.materials.begin(), s.materials.end(), [&](const Material& m) { return m.name == mat; });
    if (it == s.materials.end()) t.fail("material", "no material named \"" + mat + "\" in [[particles.materials]]");
    j.material = static_cast<int>(it - s.materials.begin());
    j.density = it->density;
    j.size = read_size(t);
    j.parcel = t.real("parcel", 1.0, Range::at_least(1.0));
    j.parcel_diameter = t.real("parcel_diameter", 0.0, Range::nonnegative());
    if (j.parcel_diameter > 0 && j.parcel != 1.0)
      t.fail("parcel_diameter", "give parcel (real particles per parcel) or parcel_diameter (equal parcels), not both");
    if (j.parcel_diameter > 0 && j.parcel_diameter < max_diameter(j.size))
      t.fail("parcel_diameter", "must be at least the largest real diameter, " + std::to_string(max_diameter(j.size)) +
                                    " m (a parcel stands for one or more real particles)");
    j.count = t.integer("count", 0, Range::nonnegative());
    j.number_rate = t.real("number_rate", 0.0, Range::nonnegative());
    j.mass_rate = t.real("mass_rate", 0.0, Range::nonnegative());
    const int modes = (j.count > 0) + (j.number_rate > 0) + (j.mass_rate > 0);
    if (modes != 1) t.fail("count", "give exactly one of count, number_rate, mass_rate (> 0)");
    j.start = t.real("start", 0.0, Range::nonnegative());
    j.stop = t.real("stop", c.t_end, Range::nonnegative());
    if (j.count == 0 && j.stop < j.start)
      t.fail("stop", "is before start = " + std::to_string(j.start) + " s: the injector would never inject");
    j.interval = t.real("interval", 1e-3, Range::positive());
    j.max_attempts = static_cast<int>(t.integer("max_attempts", 200, Range::closed(1, 1e6)));
    j.seed = static_cast<uint64_t>(t.integer("seed", 12345 + in, Range::nonnegative()));
    t.finish();
    const double scale = std::cbrt(j.parcel);
    const double sim_max = j.parcel_diameter > 0 ? j.parcel_diameter : scale * max_diameter(j.size);
    const double sim_min = j.parcel_diameter > 0 ? j.parcel_diameter : scale * min_diameter(j.size);
    for (int k = 0; k < 3; ++k)
      if (sim_max > s.box_hi[k] - s.box_lo[k])
        t.fail(j.parcel_diameter > 0 ? "parcel_diameter" : std::holds_alternative<FixedSize>(j.size) ? "diameter" : "d_max",
               "the (simulated) particle is larger than the domain along " + std::string(1, "xyz"[k]));
    d_max_all = std::max(d_max_all, sim_max);
    d_min_all = std::min(d_min_all, sim_min);
    v_inj = std::max(v_inj, norm(j.velocity));
    c.injectors.push_back(j);
  }
  if (c.injectors.empty()) d.fail("injection", "at least one [[particles.injection]] block is needed");
  c.d_min = d_min_all;
  c.d_max = d_max_all;
  s.skin = skin > 0 ? skin : 0.1 * d_max_all;
  d.raw().insert_or_assign("skin", s.skin);
  if (c.impact_velocity == 0) {
    const double height = norm(s.box_hi - s.box_lo);
    c.impact_velocity = v_inj + std::sqrt(2 * norm(s.gravity) * height);
    d.raw().insert_or_assign("impact_velocity", c.impact_velocity);
  }
}

void dem_time_step(DemCase& c, const std::string& dt_key) {
  DemSettings& s = c.settings;
  const double d_min_all = c.d_min;

  // Time step.
  c.dt_rayleigh = std::numeric_limits<double>::infinity();
  c.dt_hertz = std::numeric_limits<double>::infinity();
  const double r = 0.5 * d_min_all;
  for (size_t i = 0; i < s.materials.size(); ++i) {
    const Material& m = s.materials[i];
    if (m.fixed) continue;  // held in place: no contact dynamics of its own
    c.dt_rayleigh = std::min(c.dt_rayleigh, rayleigh_time(r, m.density, m.shear_modulus(), m.poisson_ratio));
    const double ms = 0.5 * sphere_mass(r, m.density);
    if (c.impact_velocity > 0)
      c.dt_hertz = std::min(c.dt_hertz, hertz_contact_time(ms, 0.5 * r, effective_modulus(m, m), c.impact_velocity));
  }
  if (const auto* l = std::get_if<LinearNormal>(&s.model.normal)) {
    const double ms = 0.5 * sphere_mass(r, s.materials.front().density);
    c.dt_hertz = std::numbers::pi * std::sqrt(ms / l->stiffness);  // linear contact time (undamped)
  }
  c.dt_recommended = std::min(0.2 * c.dt_rayleigh, c.dt_hertz / 20);
  const double hard = std::min(0.5 * c.dt_rayleigh, c.dt_hertz / 8);
  char msg[400];
  std::snprintf(msg, sizeof msg,
                "%s = %.4g s is above the stable DEM step: Rayleigh time %.4g s (smallest radius %.4g m), "
                "contact time %.4g s at impact speed %.3g m/s; recommended dt <= %.4g s (0.2 t_R, t_c/20)",
                dt_key.c_str(), s.dt, c.dt_rayleigh, r, c.dt_hertz, c.impact_velocity, c.dt_recommended);
  if (s.dt == 0) {
    // Nothing that moves (every material fixed): one DEM step per fluid step.
    s.dt = std::isfinite(c.dt_recommended) ? c.dt_recommended : 1e300;
  } else if (s.dt > hard) {
    char lim[64];
    std::snprintf(lim, sizeof lim, "; steps above %.4g s are refused", hard);
    throw ConfigError(std::string(msg) + lim);
  } else if (s.dt > c.dt_recommended) {
    std::fprintf(stderr, "warning: %s\n", msg);
  }
}

}  // namespace turbid
