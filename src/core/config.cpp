#include "core/config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/config_reader.hpp"
#include "core/grid.hpp"
#include "core/sediment_inflow.hpp"
#include "sediment/settling.hpp"

namespace turbid {

const char* face_name(int f) {
  static const char* names[kFaces] = {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};
  return names[f];
}

int Config::scalar_index(const std::string& name) const {
  for (size_t s = 0; s < scalars.size(); ++s)
    if (scalars[s].name == name) return int(s);
  return -1;
}

namespace {

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

FaceType face_type_of(const std::string& s) {
  if (s == "wall") return FaceType::Wall;
  if (s == "free_slip") return FaceType::FreeSlip;
  if (s == "periodic") return FaceType::Periodic;
  if (s == "inflow") return FaceType::Inflow;
  return FaceType::Outflow;
}

// [min, max] along one axis of the domain [lo, hi] (the whole axis by default). A patch must lie
// within its face (its discharge is velocity x patch area); a box (initial values) may reach
// beyond the domain, which clips it, but must overlap it.
enum class Extent { within, overlap };
std::array<double, 2> interval(TableReader& r, std::string_view key, double lo, double hi, Extent rule) {
  const auto v = r.reals(key, {lo, hi}, 2);
  if (!(v[0] < v[1])) r.fail(key, "expected [min, max] with min < max");
  char domain[80];  // (not built with std::string operator+, which trips GCC 12's -Wrestrict)
  std::snprintf(domain, sizeof domain, "[%g, %g] m", lo, hi);
  const double tol = 1e-12 * (hi - lo);
  if (rule == Extent::within && (v[0] < lo - tol || v[1] > hi + tol)) r.fail(key, std::string("must lie within the domain, ") + domain);
  if (rule == Extent::overlap && !(v[1] > lo && v[0] < hi)) r.fail(key, std::string("lies outside the domain, ") + domain);
  return {v[0], v[1]};
}

// A [[scalars]] entry is either a plain scalar (salt: excess_density_ratio, settling_velocity as
// given) or a sediment class (diameter > 0): its settling velocity then follows from the settling
// law and the grain, and its excess density ratio defaults to rho_p/rho_w - 1 (volume fraction).
void parse_scalars(TableReader& root, Config& c) {
  const FluidProperties fluid{c.density, c.nu * c.density, c.gravity};
  for (TableReader& s : root.tables("scalars")) {
    ScalarConfig sc;
    sc.name = s.text("name", "");
    if (sc.name.empty()) s.fail("name", "every [[scalars]] needs a non-empty name");
    // The name becomes CSV column names, VTK array names and file names: letters, digits, _ and -.
    if (sc.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") != std::string::npos)
      s.fail("name", "\"" + sc.name + "\" has a character other than letters, digits, _ and - (the name heads "
                     "timeseries.csv columns and ParaView arrays)");
    if (c.scalar_index(sc.name) >= 0) s.fail("name", "duplicate scalar name \"" + sc.name + "\"");
    sc.diameter = s.real("diameter", 0.0, Range::nonnegative());
    const bool grain = sc.diameter > 0.0;
    sc.grain_density = s.real("grain_density", 2650.0, Range::positive());
    if (grain && sc.grain_density < c.density)
      s.fail("grain_density", "is below fluid.density (" + format_number(c.density) +
                                  " kg/m3): such grains would rise, and the model only settles grains onto the bed");
    sc.settling_law = s.choice("settling_law", grain ? "stokes" : "constant",
                               {"constant", "stokes", "schiller_naumann", "ferguson_church"});
    sc.ferguson_church_c1 = s.real("ferguson_church_c1", 18.0, Range::positive());
    sc.ferguson_church_c2 = s.real("ferguson_church_c2", 1.0, Range::positive());
    const GrainProperties gp{sc.diameter, sc.grain_density};
    if (sc.settling_law == "constant") {
      sc.settling_velocity = s.real("settling_velocity", 0.0, Range::nonnegative());
    } else {
      if (!grain) s.fail("settling_law", "\"" + sc.settling_law + "\" needs a grain diameter > 0 (key 'diameter')");
      if (s.has("settling_velocity"))
        s.fail("settling_velocity", "is derived from settling_law = \"" + sc.settling_law +
                                        "\"; give it only with settling_law = \"constant\"");
      if (sc.settling_law == "stokes") sc.settling_velocity = settling_velocity(Stokes{}, gp, fluid);
      else if (sc.settling_law == "schiller_naumann") sc.settling_velocity = settling_velocity(SchillerNaumann{}, gp, fluid);
      else sc.settling_velocity = settling_velocity(FergusonChurch{sc.ferguson_church_c1, sc.ferguson_church_c2}, gp, fluid);
    }
    // A law outside its range (Stokes at d = 1 m would give 9e5 m/s): accepted, with a warning
    // giving the particle Reynolds number Re_p = w_s d / nu (settling_law_range, settling.hpp).
    if (const std::string range = settling_law_range(sc.settling_law, sc.settling_velocity * sc.diameter / c.nu);
        !range.empty()) {
      std::string alt;
      if (sc.settling_law == "stokes")
        alt = " (Schiller-Naumann gives " + format_number(settling_velocity(SchillerNaumann{}, gp, fluid)) +
              " m/s: settling_law = \"schiller_naumann\")";
      c.warnings.push_back("key '" + s.key_path("diameter") + "': " + format_number(sc.diameter) + " m settles at " +
                           format_number(sc.settling_velocity) + " m/s by settling_law = \"" + sc.settling_law +
                           "\", at a particle Reynolds number of " +
                           format_number(sc.settling_velocity * sc.diameter / c.nu) + ", " + range + alt);
    }
    sc.excess_density_ratio =
        s.real("excess_density_ratio", grain ? submerged_specific_gravity(gp, fluid) : 0.0, Range::any());
    sc.diffusivity = s.real("diffusivity", c.nu, Range::nonnegative());
    sc.hindered = s.boolean("hindered", false);
    if (sc.hindered) {
      if (!(sc.settling_velocity > 0.0)) s.fail("hindered", "hindered settling needs a settling velocity > 0");
      sc.hindered_exponent = RichardsonZaki::exponent(sc.settling_velocity * sc.diameter / c.nu);
    }
    sc.erosion = s.boolean("erosion", false);
    if (sc.erosion && !(grain && sc.settling_velocity > 0.0))
      s.fail("erosion", "erosion (Garcia-Parker entrainment) needs a grain class: diameter > 0 and settling velocity > 0");
    sc.solid = grain || sc.settling_velocity > 0.0;
    sc.initial = s.real("initial", 0.0, Range::nonnegative());
    for (TableReader& b : s.tables("box")) {
      Box box;
      box.x = interval(b, "x", 0.0, c.lx, Extent::overlap);
      box.y = interval(b, "y", 0.0, c.ly, Extent::overlap);
      box.z = interval(b, "z", 0.0, c.lz, Extent::overlap);
      const double v = b.real_required("value", Range::nonnegative());
      b.finish();
      sc.boxes.emplace_back(box, v);
    }
    s.finish();
    c.scalars.push_back(std::move(sc));
  }
}

// The inflow values of the scalars: `scalars = { name = value }` (a sediment class's value is its
// volume fraction), or, for a class with an excess density ratio R (buoyancy per unit value),
// `excess_density = { name = value }`, the relative excess density (rho_m - rho_w) / rho_w the
// class brings in: value / R.
void parse_patch_values(TableReader& p, const Config& c, Patch& patch) {
  patch.scalar_values.assign(c.scalars.size(), 0.0);
  TableReader vals = p.table("scalars");
  TableReader excess = p.table("excess_density");
  for (size_t s = 0; s < c.scalars.size(); ++s) {
    const std::string& name = c.scalars[s].name;
    if (!excess.has(name)) {
      patch.scalar_values[s] = vals.real(name, 0.0, Range::nonnegative());
      continue;
    }
    if (vals.has(name)) excess.fail(name, "the inflow of \"" + name + "\" is given in 'scalars' already; give one of the two");
    const double ratio = c.scalars[s].excess_density_ratio;
    if (!(ratio > 0.0)) excess.fail(name, "needs a scalar with excess_density_ratio > 0 (buoyancy per unit value)");
    patch.scalar_values[s] = excess.real(name, 0.0, Range::nonnegative()) / ratio;
  }
  vals.finish();
  excess.finish();
}

void parse_faces(TableReader& root, Config& c) {
  TableReader bnd = root.table("boundary");
  const double lengths[3] = {c.lx, c.ly, c.lz};
  const char* axes = "xyz";
  for (int f = 0; f < kFaces; ++f) {
    TableReader fr = bnd.table(face_name(f));
    FaceConfig& fc = c.faces[f];
    fc.type = face_type_of(fr.choice("type", "wall", {"wall", "free_slip", "periodic", "inflow", "outflow"}));
    const int axis = f / 2;
    const int ta = axis == 0 ? 1 : 0, tb = axis == 2 ? 1 : 2;  // tangential axes
    if (fc.type == FaceType::Outflow) fc.outflow_pressure = fr.choice("pressure", "neumann", {"neumann", "dirichlet"});
    if (fc.type != FaceType::Periodic && fr.has("particles"))
      fc.particles = fr.choice("particles", "wall", {"wall", "open"});
    if (fc.type == FaceType::Wall) {
      const auto uw = fr.reals("velocity", {0.0, 0.0, 0.0}, 3);
      if (uw[axis] != 0.0) fr.fail("velocity", "a wall moves only tangentially: its normal component must be 0");
      fc.wall_velocity = {uw[0], uw[1], uw[2]};
    }
    auto read_inflow = [&](TableReader& r, Patch& p) {
      p.velocity = r.real_required("velocity", Range::positive());
      p.profile = r.choice("profile", "uniform", {"uniform", "parabolic"});
      parse_patch_values(r, c, p);
    };
    if (fc.type == FaceType::Inflow) {
      Patch whole;
      whole.type = FaceType::Inflow;
      read_inflow(fr, whole);
      fc.patches.push_back(whole);
    }
    for (TableReader& pr : fr.tables("patch")) {
      Patch p;
      p.type = face_type_of(pr.choice("type", "inflow", {"wall", "free_slip", "inflow", "outflow"}));
      p.a = interval(pr, std::string(1, axes[ta]), 0.0, lengths[ta], Extent::within);
      p.b = interval(pr, std::string(1, axes[tb]), 0.0, lengths[tb], Extent::within);
      if (p.type == FaceType::Inflow) read_inflow(pr, p);
      if (fc.type == FaceType::Periodic) pr.fail("type", "a periodic face cannot carry patches");
      pr.finish();
      fc.patches.push_back(p);
    }
    fr.finish();
  }
  bnd.finish();
  for (int axis = 0; axis < 3; ++axis) {
    const bool lo = c.faces[2 * axis].type == FaceType::Periodic, hi = c.faces[2 * axis + 1].type == FaceType::Periodic;
    if (lo != hi)
      throw ConfigError(std::string("keys 'boundary.") + face_name(2 * axis) + ".type' and 'boundary." +
                        face_name(2 * axis + 1) + ".type': periodic must be set on both faces of an axis");
  }
  if (c.periodic(1)) throw ConfigError("key 'boundary.y_lo.type': y (vertical) cannot be periodic; use wall or free_slip");
  for (int f : {2, 3})
    if (c.faces[f].type == FaceType::Inflow || c.faces[f].type == FaceType::Outflow || !c.faces[f].patches.empty())
      throw ConfigError(std::string("key 'boundary.") + face_name(f) +
                        "': the bottom and top faces take wall or free_slip only");
}

// A patch other than an inflow takes the boundary cells whose centre it holds (an inflow also
// takes the cells it partly covers, flow/boundary.cpp): one that holds no centre would do
// nothing, which is always a mistake in the case.
void check_patches_select_cells(const Config& c) {
  const std::vector<double> yf =
      c.stretching == "faces" ? c.y_faces : stretched_faces(c.stretching, c.ny, c.ly, c.stretch_beta);
  auto any_centre = [&](int axis, std::array<double, 2> iv) {
    const int n = axis == 0 ? c.nx : axis == 1 ? c.ny : c.nz;
    for (int t = 0; t < n; ++t) {
      // (as flow/boundary.cpp's coord(): (t + 1/2) dx with dx = lx / nx formed first)
      const double x = axis == 0 ? (t + 0.5) * (c.lx / c.nx) : axis == 1 ? 0.5 * (yf[t] + yf[t + 1]) : (t + 0.5) * (c.lz / c.nz);
      if (x >= iv[0] && x <= iv[1]) return true;
    }
    return false;
  };
  for (int f = 0; f < kFaces; ++f) {
    const int axis = f / 2, ta = axis == 0 ? 1 : 0, tb = axis == 2 ? 1 : 2;
    // (an inflow face keeps its whole-face inflow as patch 0, before the listed ones)
    const std::size_t first = c.faces[f].type == FaceType::Inflow ? 1 : 0;
    for (std::size_t n = first; n < c.faces[f].patches.size(); ++n) {
      const Patch& p = c.faces[f].patches[n];
      if (p.type == FaceType::Inflow) continue;
      if (!any_centre(ta, p.a) || !any_centre(tb, p.b))
        throw ConfigError(std::string("key 'boundary.") + face_name(f) + ".patch[" + std::to_string(n - first) +
                          "]': holds no boundary cell centre on this mesh (a patch other than an inflow takes the "
                          "cells whose centre it holds); widen it or refine the grid");
    }
  }
}

}  // namespace

Config parse_config(toml::table& doc) {
  Config c;
  c.warnings = expand_sediment_inflow(doc);  // [sediment_inflow] -> classes, patch values, injector
  TableReader root(doc, "");
  {
    TableReader d = root.table("domain");
    const auto len = d.reals("length", {1.0, 1.0, 1.0}, 3, Range::positive());
    c.lx = len[0];
    c.ly = len[1];
    c.lz = len[2];
    c.slope = d.real("slope", 0.0, Range::closed(-1.0, 1.0));
    c.gravity = d.real("gravity", 9.81, Range::nonnegative());
    c.vertical = d.choice("vertical", "y", {"y", "x"});
    if (c.vertical == "x" && c.slope != 0.0) d.fail("vertical", "\"x\" takes no bed slope (domain.slope = 0)");
    const auto f = d.reals("body_force", {0.0, 0.0, 0.0}, 3);
    c.body_force = {f[0], f[1], f[2]};
    d.finish();
  }
  {
    TableReader g = root.table("grid");
    // Checked before any cast to int: 2^24 cells along an axis is far beyond any machine's memory.
    const auto n = g.integers("cells", {16, 16, 1}, 3, Range::closed(1, 16777216));
    c.nx = int(n[0]);
    c.ny = int(n[1]);
    c.nz = int(n[2]);
    if (c.nx < 2) g.fail("cells", "nx must be at least 2");
    if (c.ny < 2) g.fail("cells", "ny must be at least 2");
    c.stretching = g.choice("stretching", "uniform", {"uniform", "tanh_bottom", "tanh_both", "faces"});
    // Read whatever the stretching, so that --set grid.stretching=... works on any case.
    c.stretch_beta = g.real("beta", 2.0, Range::positive());
    if (c.stretching == "faces") {
      if (!g.has("y_faces"))
        g.fail("y_faces", "is required with stretching = \"faces\": the ny + 1 = " + std::to_string(c.ny + 1) +
                              " face heights, increasing from 0 to domain.length[1]");
      c.y_faces = g.reals("y_faces", {}, size_t(c.ny + 1), Range::closed(0.0, c.ly));
      for (int j = 0; j < c.ny; ++j)
        if (!(c.y_faces[j] < c.y_faces[j + 1])) g.fail("y_faces", "face heights must increase strictly");
      if (std::abs(c.y_faces[0]) > 1e-12 * c.ly || std::abs(c.y_faces[c.ny] - c.ly) > 1e-12 * c.ly)
        g.fail("y_faces", "must start at 0 and end at domain.length[1]");
      c.y_faces[0] = 0.0;  // exactly (accepted within 1e-12 of them)
      c.y_faces[c.ny] = c.ly;
    }
    const auto p = g.integers("ranks", {0, 0}, 2, Range::nonnegative());
    c.px = int(p[0]);
    c.pz = int(p[1]);
    c.sweep_cache_kib = g.real("sweep_cache_kib", 4096.0, Range::positive());
    c.check_memory = g.boolean("check_memory", true);
    g.finish();
  }
  {
    TableReader f = root.table("fluid");
    c.nu = f.real("viscosity", 1.0e-6, Range::positive());
    c.density = f.real("density", 998.2, Range::positive());
    c.solve_fluid = f.boolean("solve", true);
    f.finish();
  }
  {
    TableReader t = root.table("time");
    c.t_end = t.real_required("end", Range::positive());
    c.cfl = t.real("cfl", 0.4, Range{0.0, 1.0, true, false});
    c.dt_max = t.real("dt_max", 1.0e3, Range::positive());
    c.dt_fixed = t.real("dt", 0.0, Range::nonnegative());
    c.implicit_vertical_diffusion = t.boolean("implicit_vertical_diffusion", false);
    c.max_steps = t.integer("max_steps", -1, Range::at_least(-1));
    t.finish();
  }
  {
    TableReader l = root.table("les");
    c.les_model = l.choice("model", "smagorinsky", {"smagorinsky", "wale", "none"});
    // Every model's constants are read whatever the model, so --set les.model=... works on any case.
    c.cs = l.real("cs", 0.17, Range::positive());
    c.van_driest = l.boolean("van_driest", true);
    c.a_plus = l.real("a_plus", 25.0, Range::positive());
    c.cw = l.real("cw", 0.5, Range::positive());
    c.schmidt_sgs_mode = l.choice("schmidt_sgs_model", "constant", {"constant", "dynamic"});
    c.schmidt_sgs = l.real("schmidt_sgs", 1.0, Range::positive());
    l.finish();
  }
  parse_scalars(root, c);
  parse_faces(root, c);
  check_patches_select_cells(c);
  {
    TableReader i = root.table("initial");
    const auto v = i.reals("velocity", {0.0, 0.0, 0.0}, 3);
    c.initial_velocity = {v[0], v[1], v[2]};
    c.perturbation = i.real("perturbation", 0.0, Range::nonnegative());
    c.modes = i.real("modes", 0.0, Range::nonnegative());
    c.seed = i.integer("seed", 1, Range::at_least(0));
    i.finish();
  }
  {
    TableReader d = root.table("diagnostics");
    c.front_scalar = d.text("front_scalar", c.scalars.empty() ? "" : c.scalars[0].name);
    if (!c.front_scalar.empty() && c.scalar_index(c.front_scalar) < 0)
      d.fail("front_scalar", "\"" + c.front_scalar + "\" is not the name of a [[scalars]] entry");
    c.front_threshold = d.real("front_threshold", 0.01, Range{0.0, 1.0, true, true});
    c.front_origin = d.real("front_origin", 0.0, Range::closed(0.0, c.lx));
    // Optional lists (no default written: an empty array is not a valid value).
    if (d.has("stations")) c.profile_stations = d.reals("stations", {}, 0, Range::closed(0.0, c.lx));
    if (d.has("sample_times")) {
      c.sample_times = d.reals("sample_times", {}, 0, Range::nonnegative());
      for (size_t q = 1; q < c.sample_times.size(); ++q)
        if (!(c.sample_times[q - 1] < c.sample_times[q])) d.fail("sample_times", "times must increase strictly");
      // Kept (a restart with a later time.end writes them), with a warning: a shortened case
      // (--set time.end) leaves its later samples out.
      const auto late = std::find_if(c.sample_times.begin(), c.sample_times.end(), [&](double t) { return t > c.t_end; });
      if (late != c.sample_times.end())
        c.warnings.push_back("key '" + d.key_path("sample_times") + "': " +
                             std::to_string(c.sample_times.end() - late) + " sample time(s) from " +
                             format_number(*late) + " s on are after time.end = " + format_number(c.t_end) +
                             " s: this run does not write them (the final sample is written at time.end)");
    }
    // The particles' budget and deposit per size bin (edges of the real diameter).
    if (d.has("particle_bins")) {
      if (!root.has("particles")) d.fail("particle_bins", "needs a [particles] section");
      c.particle_bins = d.reals("particle_bins", {}, 0, Range::positive());
      if (c.particle_bins.size() < 2) d.fail("particle_bins", "needs at least two edges (one bin)");
      for (size_t q = 1; q < c.particle_bins.size(); ++q)
        if (!(c.particle_bins[q - 1] < c.particle_bins[q])) d.fail("particle_bins", "edges must increase strictly");
    }
    if (root.has("particles")) c.particle_bed_speed = d.real("particle_bed_speed", 1e-3, Range::positive());
    c.bed_porosity = d.real("bed_porosity", 0.4, Range{0.0, 1.0, true, false});
    d.finish();
  }
  {
    TableReader o = root.table("output");
    c.output_interval = o.real("interval", c.t_end / 200.0, Range::positive());
    c.snapshot_interval = o.real("snapshot_interval", 0.0, Range::nonnegative());
    c.checkpoint_interval = o.real("checkpoint_interval", 0.0, Range::nonnegative());
    c.plots = o.boolean("plots", true);
    // Every output time is reached by adding its interval: at most 1e8 of them (a loop that
    // never ends when the interval falls below the spacing of the doubles near time.end).
    for (const auto& [key, interval] : {std::pair<const char*, double>{"interval", c.output_interval},
                                        {"snapshot_interval", c.snapshot_interval},
                                        {"checkpoint_interval", c.checkpoint_interval}})
      if (interval > 0 && c.t_end / interval > 1e8) {
        char b[200];
        std::snprintf(b, sizeof b, "%g s would make %.3g outputs up to time.end = %g s; at most 1e8 (a larger interval, "
                                   "or 0 for the snapshots and checkpoints at the end only)", interval, c.t_end / interval, c.t_end);
        o.fail(key, b);
      }
    o.finish();
  }
  parse_statistics(root, c);
  c.particles = root.has("particles");
  root.leave_to_others("particles");
  root.leave_to_others("sediment_inflow");  // expanded above
  root.finish();
  // A run that could never finish: more than 1e9 steps of a fixed time.dt, or of the advective
  // limit of the fastest inflow (issue 29, item 12: time.dt = 1e-300, an inflow of 1e12 m/s).
  {
    char b[240];
    if (c.dt_fixed > 0 && c.t_end / c.dt_fixed > 1e9) {
      std::snprintf(b, sizeof b, "key 'time.dt': %g s would take %.3g steps to time.end = %g s; at most 1e9", c.dt_fixed,
                    c.t_end / c.dt_fixed, c.t_end);
      throw ConfigError(b);
    }
    const std::vector<double> yf =
        c.stretching == "faces" ? c.y_faces : stretched_faces(c.stretching, c.ny, c.ly, c.stretch_beta);
    double h_y = c.ly;
    for (int j = 0; j < c.ny; ++j) h_y = std::min(h_y, yf[size_t(j + 1)] - yf[size_t(j)]);
    // A stretching so strong that the smallest cell is below 1/1000 of the mean (grid.beta = 6 on
    // the channel's 40 rows: 1/5800) leaves the pressure solve's round-off above the divergence
    // check of the start (2e-10 there; 3.7e-11 at 1/970); beta = 20 makes a cell of 0 m.
    const double mean_y = c.ly / c.ny;
    if (!(h_y > 1e-3 * mean_y)) {
      std::snprintf(b, sizeof b, "%s: the smallest cell is %.3g m, 1/%.3g of the mean height %.3g m of the %d rows; at most "
                    "1/1000 (a smaller %s)", c.stretching == "faces" ? "the face heights" : "the stretching",
                    h_y, mean_y / h_y, mean_y, c.ny, c.stretching == "faces" ? "spread of the faces" : "grid.beta");
      throw ConfigError(std::string("key '") + (c.stretching == "faces" ? "grid.y_faces" : "grid.beta") + "': " + b);
    }
    double h = std::min(c.lx / c.nx, h_y);
    if (c.nz > 1) h = std::min(h, c.lz / c.nz);
    // An initial velocity (or noise) that no step could follow: 1e300 m/s overflowed the first
    // projection, reported as a divergence left by the boundary conditions.
    const double u0 = std::abs(c.initial_velocity[0]) + std::abs(c.initial_velocity[1]) +
                      std::abs(c.initial_velocity[2]) + c.perturbation + c.modes;
    if (c.dt_fixed == 0 && c.solve_fluid && !(c.t_end * u0 / (c.cfl * h) <= 1e9)) {
      std::snprintf(b, sizeof b, "key 'initial.%s': %g m/s through cells of %.3g m would take %.3g steps to time.end = "
                    "%g s (cfl %g); at most 1e9", c.perturbation > u0 - c.perturbation ? "perturbation" : "velocity", u0,
                    h, c.t_end * u0 / (c.cfl * h), c.t_end, c.cfl);
      throw ConfigError(b);
    }
    for (int f = 0; f < kFaces; ++f)
      for (size_t q = 0; q < c.faces[f].patches.size(); ++q) {
        const Patch& p = c.faces[f].patches[q];
        const double steps = p.type == FaceType::Inflow ? c.t_end * 1.5 * p.velocity / (c.cfl * h) : 0.0;
        if (c.dt_fixed == 0 && steps > 1e9) {
          // A whole-face inflow is the face's first patch; painted patches follow it.
          const int whole = c.faces[f].type == FaceType::Inflow ? 1 : 0;
          const std::string key = q < size_t(whole) ? std::string(face_name(f)) + ".velocity"
                                                    : std::string(face_name(f)) + ".patch[" + std::to_string(q - whole) + "].velocity";
          std::snprintf(b, sizeof b, "key 'boundary.%s': %g m/s through cells of %.3g m would take %.3g steps to "
                        "time.end = %g s (cfl %g); at most 1e9", key.c_str(), p.velocity, h, steps, c.t_end, c.cfl);
          throw ConfigError(b);
        }
      }
  }
  if (c.vertical == "x" && !c.scalars.empty())
    throw ConfigError("key 'domain.vertical': \"x\" is for cases without [[scalars]] (the sediment classes settle "
                      "along -y onto the bed at y_lo)");
  if (!c.solve_fluid) {
    // Particles alone: nothing of the water is computed, so nothing may depend on it.
    if (!c.particles)
      throw ConfigError("key 'fluid.solve': false leaves nothing to simulate: a particle-only case needs a [particles] "
                        "section");
    if (!c.scalars.empty())
      throw ConfigError("key 'fluid.solve': false, but the case has [[scalars]], which the water carries; remove them "
                        "or solve the fluid");
    if (c.dt_fixed > 0)
      throw ConfigError("key 'time.dt': a particle-only case (fluid.solve = false) steps with particles.dt; leave "
                        "time.dt at 0");
  }
  for (int f = 0; f < kFaces; ++f) {
    // A Dirichlet-pressure outflow must cover its whole face: the FFT solver needs one pressure
    // condition per face.
    const FaceConfig& fc = c.faces[f];
    if (fc.type == FaceType::Outflow && fc.outflow_pressure == "dirichlet" && !fc.patches.empty())
      throw ConfigError(std::string("key 'boundary.") + face_name(f) +
                        ".pressure': a dirichlet outflow must cover the whole face (no patches)");
  }
  return c;
}

}  // namespace turbid
