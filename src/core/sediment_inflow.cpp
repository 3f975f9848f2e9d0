#include "core/sediment_inflow.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/config_reader.hpp"
#include "sediment/settling.hpp"

namespace turbid {
namespace {

constexpr int kGauss = 16;
struct GaussLegendre {
  std::array<double, kGauss> x{}, w{};
  GaussLegendre() {  // nodes by Newton on P_n from the Chebyshev guesses
    const double pi = std::acos(-1.0);
    for (int i = 0; i < kGauss; ++i) {
      double z = std::cos(pi * (i + 0.75) / (kGauss + 0.5)), dp = 0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = z;
        for (int k = 2; k <= kGauss; ++k) {
          const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
          p0 = p1, p1 = p2;
        }
        dp = kGauss * (z * p1 - p0) / (z * z - 1);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2 / ((1 - z * z) * dp * dp);
    }
  }
};

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

const char* kFaces[] = {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};

toml::array& array_of(toml::table& t, std::string_view key) {
  if (!t.contains(key)) t.insert(key, toml::array{});
  toml::array* a = t[key].as_array();
  if (!a) throw ConfigError("key '" + std::string(key) + "': expected an array of tables");
  return *a;
}
toml::table& table_of(toml::table& t, std::string_view key, const std::string& path) {
  if (!t.contains(key)) t.insert(key, toml::table{});
  toml::table* s = t[key].as_table();
  if (!s) throw ConfigError("key '" + path + "': expected a table");
  return *s;
}

struct FineClass {
  double diameter, fraction;  // Stokes-equivalent diameter, mass fraction of the whole
};
struct CoarseInjector {
  double fraction;            // mass fraction of the whole
  std::string distribution;   // "rosin_rammler" or "fixed"
  double d_min = 0, d_max = 0, d = 0;
};


std::vector<std::string> names_in(const toml::table& t, std::string_view key) {
  std::vector<std::string> v;
  if (const toml::array* a = t[key].as_array())
    for (const toml::node& n : *a) v.push_back(n.value_or(std::string()));
  return v;
}
bool named(const toml::node& n, const std::vector<std::string>& names) {
  const toml::table* t = n.as_table();
  return t && std::find(names.begin(), names.end(), (*t)["name"].value_or(std::string())) != names.end();
}
// Removes what an earlier expansion generated (recorded in the table's generated_* keys).
void strip_generated(toml::table& doc, toml::table& st) {
  const auto classes = names_in(st, "generated_classes"), injectors = names_in(st, "generated_injectors");
  const bool particles = st["generated_particles"].value_or(false);
  const auto material = names_in(st, "generated_material");
  for (const char* k : {"generated_classes", "generated_injectors", "generated_particles", "generated_material", "generated_d_cut"})
    st.erase(k);
  if (toml::array* a = doc["scalars"].as_array()) {
    for (size_t i = a->size(); i-- > 0;)
      if (named((*a)[i], classes)) a->erase(a->begin() + std::ptrdiff_t(i));
    if (a->empty()) doc.erase("scalars");
  }
  auto strip_patch = [&](toml::node* n) {
    toml::table* p = n ? n->as_table() : nullptr;
    if (!p) return;
    if (toml::table* ex = (*p)["excess_density"].as_table()) {
      for (const std::string& c : classes) ex->erase(c);
      if (ex->empty()) p->erase("excess_density");
    }
  };
  if (toml::table* b = doc["boundary"].as_table())
    for (auto&& [k, face] : *b) {
      strip_patch(&face);
      if (toml::table* ft = face.as_table())
        if (toml::array* ps = (*ft)["patch"].as_array())
          for (toml::node& p : *ps) strip_patch(&p);
    }
  if (particles) {
    doc.erase("particles");
  } else if (toml::array* a = doc["particles"]["injection"].as_array()) {
    for (size_t i = a->size(); i-- > 0;)
      if (named((*a)[i], injectors)) a->erase(a->begin() + std::ptrdiff_t(i));
    if (toml::array* m = doc["particles"]["materials"].as_array())
      for (size_t i = m->size(); i-- > 0;)
        if (named((*m)[i], material)) m->erase(m->begin() + std::ptrdiff_t(i));
  }
}

}  // namespace

double rosin_rammler_moment(double d63, double spread, int k, double a, double b) {
  static const GaussLegendre gl;
  if (!(b > a)) return 0.0;
  constexpr int kSub = 64;
  const double la = std::log(a), h = (std::log(b) - la) / kSub;
  double sum = 0;
  for (int s = 0; s < kSub; ++s) {
    const double mid = la + (s + 0.5) * h;
    for (int i = 0; i < kGauss; ++i) {
      const double d = std::exp(mid + 0.5 * h * gl.x[i]), x = std::pow(d / d63, spread);
      // d^k f(d) dd = d^k * n x e^{-x} / d * d(ln d)
      sum += gl.w[i] * std::pow(d, k) * spread * x * std::exp(-x);
    }
  }
  return 0.5 * h * sum;
}

double rosin_rammler_mass_moment(const RosinRammlerSize& s, int k, double a, double b) {
  return rosin_rammler_moment(s.d63, s.spread, s.mass_basis ? k - 3 : k, a, b);
}

double rosin_rammler_mass_fraction(const RosinRammlerSize& s, double a, double b) {
  a = std::max(a, s.d_min), b = std::min(b, s.d_max);
  return rosin_rammler_mass_moment(s, 3, a, b) / rosin_rammler_mass_moment(s, 3, s.d_min, s.d_max);
}

std::vector<std::string> expand_sediment_inflow(toml::table& doc) {
  std::vector<std::string> warnings;
  toml::table* st = doc["sediment_inflow"].as_table();
  if (!doc.contains("sediment_inflow")) return warnings;
  if (!st) throw ConfigError("key 'sediment_inflow': expected a table");
  strip_generated(doc, *st);  // a resolved configuration: expanded again from the table as it is now
  TableReader r(*st, "sediment_inflow");
  const std::string face = r.choice("face", "x_lo", {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"});
  const double excess = r.real_required("excess_density", Range::positive());
  const double rho_s = r.real("grain_density", 2650.0, Range::positive());
  const std::string dist = r.choice("distribution", "rosin_rammler", {"rosin_rammler", "table"});
  const long n_fine = r.integer("fine_classes", 3, Range::closed(0, 1000));
  const std::string prefix = r.text("name", "fine");
  const std::string law = r.choice("settling_law", "stokes", {"stokes", "schiller_naumann", "ferguson_church"});
  const bool has_diff = r.has("diffusivity");
  const double diffusivity = has_diff ? r.real("diffusivity", 0.0, Range::nonnegative()) : 0.0;
  const bool erosion = r.boolean("erosion", false);
  const double parcel_d = r.has("parcel_diameter") ? r.real("parcel_diameter", 0.0, Range::positive()) : 0.0;
  const bool has_interval = r.has("interval");
  const double interval = has_interval ? r.real("interval", 0.0, Range::positive()) : 0.0;
  std::string material = r.has("material") ? r.text("material", "") : "";

  // The inflow patch: the face itself (type = "inflow") or its first [[boundary.FACE.patch]] inflow.
  const int f = int(std::find_if(std::begin(kFaces), std::end(kFaces), [&](const char* n) { return face == n; }) - std::begin(kFaces));
  const int axis = f / 2, ta = axis == 0 ? 1 : 0, tb = axis == 2 ? 1 : 2;
  const char* axes = "xyz";
  double len[3] = {1.0, 1.0, 1.0};
  if (const toml::array* l = doc["domain"]["length"].as_array(); l && l->size() == 3)
    for (int k = 0; k < 3; ++k) len[k] = (*l)[size_t(k)].value_or(1.0);
  const double rho_w = doc["fluid"]["density"].value_or(998.2);
  const double R = rho_s / rho_w - 1.0;
  if (!(R > 0)) r.fail("grain_density", "must exceed fluid.density (" + num(rho_w) + " kg/m3)");
  toml::table* ft = doc["boundary"][face].as_table();
  toml::table* patch = nullptr;
  double area = 0, height = 0;  // the patch's extent along y (x and z faces)
  std::string patch_key = "boundary." + face;
  if (ft && ft->get("type") && ft->get("type")->value_or(std::string()) == "inflow") {
    patch = ft, area = len[ta] * len[tb], height = len[1];
  } else if (ft) {
    if (toml::array* ps = ft->get("patch") ? ft->get("patch")->as_array() : nullptr) {
      for (size_t n = 0; n < ps->size() && !patch; ++n) {
        toml::table* p = (*ps)[n].as_table();
        if (!p || (p->get("type") && p->get("type")->value_or(std::string()) != "inflow")) continue;
        auto extent = [&](int a) {
          const toml::array* e = p->get(std::string(1, axes[a])) ? p->get(std::string(1, axes[a]))->as_array() : nullptr;
          return e && e->size() == 2 ? (*e)[1].value_or(len[a]) - (*e)[0].value_or(0.0) : len[a];
        };
        patch = p, area = extent(ta) * extent(tb), patch_key += ".patch[" + std::to_string(n) + "]";
        height = extent(1);
      }
    }
  }
  if (!patch) r.fail("face", "boundary." + face + " has no inflow patch (type = \"inflow\" or a [[boundary." + face + ".patch]])");
  const double u = patch->get("velocity") ? patch->get("velocity")->value_or(0.0) : 0.0;
  if (!(u > 0) || !(area > 0))
    throw ConfigError("key '" + patch_key + ".velocity': the sediment inflow needs an inflow velocity > 0 on a patch of positive area");
  const double c_total = excess / R;
  const double mass_flux = rho_s * c_total * area * u;  // kg/s of all sizes

  // d_cut = "auto": the diameter whose Rouse number w_s / (kappa u*) is auto_rouse, with u* of the
  // inflow from Blasius' friction factor at Re = U h / nu (h: the patch's height).
  double d_cut = 12e-6, u_star = 0;
  const bool auto_cut = r.has("d_cut") && r.raw().get("d_cut")->is_string();
  if (auto_cut) {
    if (r.text("d_cut", "") != "auto") r.fail("d_cut", "takes a diameter [m] or \"auto\"");
    if (axis == 1) r.fail("d_cut", "is \"auto\", which needs the inflow on an x or z face (its height sets u*)");
    const double rouse = r.real("auto_rouse", 0.05, Range::positive());
    const double nu = doc["fluid"]["viscosity"].value_or(1e-6), g = doc["domain"]["gravity"].value_or(9.81);
    const double re = u * height / nu, lambda = re < 2300 ? 64 / re : 0.3164 / std::pow(re, 0.25);
    u_star = u * std::sqrt(lambda / 8);
    const double w_target = rouse * 0.41 * u_star;
    const FluidProperties fluid{rho_w, nu * rho_w, g};
    auto ws = [&](double d) {
      const GrainProperties gp{d, rho_s};
      if (law == "stokes") return settling_velocity(Stokes{}, gp, fluid);
      if (law == "schiller_naumann") return settling_velocity(SchillerNaumann{}, gp, fluid);
      return settling_velocity(FergusonChurch{}, gp, fluid);
    };
    double lo = 1e-8, hi = 1e-2;  // bisection in ln d: w_s rises with d
    for (int it = 0; it < 200 && hi / lo > 1 + 1e-13; ++it) {
      const double mid = std::sqrt(lo * hi);
      (ws(mid) < w_target ? lo : hi) = mid;
    }
    d_cut = std::sqrt(lo * hi);
  } else {
    d_cut = r.real("d_cut", 12e-6, Range::positive());
  }

  std::vector<FineClass> fines;
  std::vector<CoarseInjector> coarse;
  auto edges = [&](double lo, double hi) {  // n_fine log-spaced bins over [lo, hi]
    std::vector<double> e(size_t(n_fine) + 1);
    for (long i = 0; i <= n_fine; ++i) e[size_t(i)] = lo * std::pow(hi / lo, double(i) / double(n_fine));
    e.front() = lo, e.back() = hi;
    return e;
  };
  double fine_fraction = 0;
  std::string range;
  if (dist == "rosin_rammler") {
    RosinRammlerSize s;
    s.d63 = r.real_required("d63", Range::positive());
    s.spread = r.real_required("spread", Range::positive());
    s.d_min = r.real_required("d_min", Range::positive());
    s.d_max = r.real_required("d_max", Range::positive());
    s.mass_basis = r.choice("basis", "number", {"number", "mass"}) == "mass";
    if (!(s.d_max > s.d_min)) r.fail("d_max", "must exceed d_min (" + num(s.d_min) + " m)");
    range = "[" + num(s.d_min) + ", " + num(s.d_max) + "] m";
    const double hi = std::min(d_cut, s.d_max);
    fine_fraction = d_cut > s.d_min ? rosin_rammler_mass_fraction(s, s.d_min, hi) : 0.0;
    // The classes' bins: fine_edges as given, or fine_classes log-spaced bins of [d_min, cut].
    std::vector<double> e;
    if (r.has("fine_edges")) {
      e = r.reals("fine_edges", {}, 0, Range::positive());
      if (e.size() < 2) r.fail("fine_edges", "needs at least two edges (one class)");
      for (size_t i = 1; i < e.size(); ++i)
        if (!(e[i] > e[i - 1])) r.fail("fine_edges", "must increase strictly");
      if (std::abs(e.front() / s.d_min - 1) > 1e-9 || std::abs(e.back() / hi - 1) > 1e-9)
        r.fail("fine_edges", "must run from d_min = " + num(s.d_min) + " m to min(d_cut, d_max) = " + num(hi) +
                                 " m, not [" + num(e.front()) + ", " + num(e.back()) + "] m");
      e.front() = s.d_min, e.back() = hi;
    } else if (n_fine > 0 && hi > s.d_min) {
      e = edges(s.d_min, hi);
    }
    if (fine_fraction > 0 && e.empty())
      r.fail("fine_classes", "is 0, but " + num(fine_fraction) + " of the mass lies below d_cut = " + num(d_cut) + " m");
    if (fine_fraction > 0) {
      const double total = rosin_rammler_mass_moment(s, 3, s.d_min, s.d_max);
      for (size_t i = 0; i + 1 < e.size(); ++i) {
        const double m3 = rosin_rammler_mass_moment(s, 3, e[size_t(i)], e[size_t(i) + 1]);
        const double m5 = rosin_rammler_mass_moment(s, 5, e[size_t(i)], e[size_t(i) + 1]);
        fines.push_back({std::sqrt(m5 / m3), m3 / total});
      }
    }
    if (d_cut < s.d_max)
      coarse.push_back({1.0 - fine_fraction, "rosin_rammler", std::max(d_cut, s.d_min), s.d_max, 0.0});
    if (d_cut <= s.d_min) warnings.push_back("sediment_inflow.d_cut = " + num(d_cut) + " m lies below the distribution's range " + range + ": all the sediment is Lagrangian (particles)");
    if (d_cut >= s.d_max) warnings.push_back("sediment_inflow.d_cut = " + num(d_cut) + " m lies above the distribution's range " + range + ": all the sediment is Eulerian (classes)");
  } else {
    const auto sizes = r.reals("sizes", {}, 0, Range::positive());
    const auto frac = r.reals("mass_fractions", {}, sizes.size(), Range::nonnegative());
    for (size_t i = 1; i < sizes.size(); ++i)
      if (!(sizes[i] > sizes[i - 1])) r.fail("sizes", "must increase strictly");
    double sum = 0;
    for (double f : frac) sum += f;
    if (std::abs(sum - 1.0) > 1e-6) r.fail("mass_fractions", "sum to " + num(sum) + ", not 1");
    range = "[" + num(sizes.front()) + ", " + num(sizes.back()) + "] m";
    std::vector<double> m2(size_t(std::max(n_fine, 1L)), 0.0), m0(m2.size(), 0.0);
    for (size_t i = 0; i < sizes.size(); ++i) {
      const double f = frac[i] / sum;
      if (sizes[i] >= d_cut) {
        if (f > 0) coarse.push_back({f, "fixed", 0, 0, sizes[i]});
        continue;
      }
      fine_fraction += f;
      if (n_fine == 0) continue;
      // log-spaced bins over [smallest size, d_cut)
      const double t = sizes.front() < d_cut ? std::log(sizes[i] / sizes.front()) / std::log(d_cut / sizes.front()) : 0.0;
      const size_t b = std::min(size_t(t * double(n_fine)), size_t(n_fine) - 1);
      m0[b] += f, m2[b] += f * sizes[i] * sizes[i];
    }
    if (fine_fraction > 0 && n_fine == 0)
      r.fail("fine_classes", "is 0, but " + num(fine_fraction) + " of the mass lies below d_cut = " + num(d_cut) + " m");
    for (size_t b = 0; b < m0.size() && fine_fraction > 0; ++b)
      if (m0[b] > 0) fines.push_back({std::sqrt(m2[b] / m0[b]), m0[b]});  // empty bins make no class
    if (d_cut <= sizes.front()) warnings.push_back("sediment_inflow.d_cut = " + num(d_cut) + " m lies below the distribution's range " + range + ": all the sediment is Lagrangian (particles)");
    if (d_cut > sizes.back()) warnings.push_back("sediment_inflow.d_cut = " + num(d_cut) + " m lies above the distribution's range " + range + ": all the sediment is Eulerian (classes)");
  }
  r.finish();


  // The Eulerian classes and their share of the excess density.
  toml::array& scalars = array_of(doc, "scalars");
  toml::table& ex = table_of(*patch, "excess_density", patch_key + ".excess_density");
  for (size_t i = 0; i < fines.size(); ++i) {
    const std::string name = prefix + "_" + std::to_string(i + 1);
    for (const toml::node& s : scalars)
      if (s.as_table() && (*s.as_table())["name"].value_or(std::string()) == name)
        r.fail("name", "the generated class \"" + name + "\" is a [[scalars]] name already");
    if (ex.contains(name)) r.fail("name", "the generated class \"" + name + "\" is in " + patch_key + ".excess_density already");
    toml::table sc{{"name", name}, {"diameter", fines[i].diameter}, {"grain_density", rho_s}, {"settling_law", law}};
    if (has_diff) sc.insert("diffusivity", diffusivity);
    if (erosion) sc.insert("erosion", true);
    scalars.push_back(std::move(sc));
    ex.insert(name, excess * fines[i].fraction);
  }
  if (scalars.empty()) doc.erase("scalars");
  if (ex.empty()) patch->erase("excess_density");

  // All of it Eulerian: a [particles] section with no injector of its own has nothing to carry.
  if (coarse.empty() && doc.contains("particles")) {
    const toml::array* own = doc["particles"]["injection"].as_array();
    if (!own || own->empty()) {
      doc.erase("particles");
      if (toml::table* dg = doc["diagnostics"].as_table())
        for (const char* k : {"particle_bins", "particle_bed_speed"}) dg->erase(k);
      warnings.push_back("sediment_inflow: no sediment above d_cut, so no particles: the [particles] section (no injector of its own) and the particle diagnostics are left out");
    }
  }
  // The Lagrangian part: one inflow injector (one per coarse size of a table).
  const bool made_particles = !coarse.empty() && !doc.contains("particles");
  std::string made_material;
  if (!coarse.empty()) {
    toml::table& parts = table_of(doc, "particles", "particles");
    toml::array& mats = array_of(parts, "materials");
    if (material.empty()) material = mats.empty() ? "sediment" : (*mats[0].as_table())["name"].value_or(std::string());
    toml::table* mat = nullptr;
    for (toml::node& m : mats)
      if (m.as_table() && (*m.as_table())["name"].value_or(std::string()) == material) mat = m.as_table();
    if (!mat) {
      if (r.has("material")) r.fail("material", "no material named \"" + material + "\" in [[particles.materials]]");
      mats.push_back(toml::table{{"name", material}, {"density", rho_s}});
      made_material = material;
    } else if (std::abs((*mat)["density"].value_or(2650.0) - rho_s) > 1e-9 * rho_s) {
      r.fail("grain_density", "is " + num(rho_s) + " kg/m3 but the particles' material \"" + material + "\" has density " +
                                  num((*mat)["density"].value_or(2650.0)));
    }
    toml::array& inj = array_of(parts, "injection");
    for (size_t k = 0; k < coarse.size(); ++k) {
      const CoarseInjector& cj = coarse[k];
      toml::table t{{"name", coarse.size() == 1 ? std::string("coarse") : "coarse_" + std::to_string(k + 1)},
                    {"mode", "inflow"}, {"face", face}, {"material", material}, {"distribution", cj.distribution}};
      if (cj.distribution == "rosin_rammler") {
        t.insert("d63", (*st)["d63"].value_or(0.0));
        t.insert("spread", (*st)["spread"].value_or(0.0));
        t.insert("d_min", cj.d_min);
        t.insert("d_max", cj.d_max);
        t.insert("basis", (*st)["basis"].value_or(std::string("number")));
      } else {
        t.insert("diameter", cj.d);
      }
      if (parcel_d > 0) t.insert("parcel_diameter", parcel_d);
      t.insert("mass_rate", cj.fraction * mass_flux);
      if (has_interval) t.insert("interval", interval);
      inj.push_back(std::move(t));
    }
  }
  toml::array gen_classes, gen_injectors;
  for (size_t i = 0; i < fines.size(); ++i) gen_classes.push_back(prefix + "_" + std::to_string(i + 1));
  for (size_t k = 0; k < coarse.size(); ++k)
    gen_injectors.push_back(coarse.size() == 1 ? std::string("coarse") : "coarse_" + std::to_string(k + 1));
  st->insert_or_assign("generated_classes", std::move(gen_classes));
  if (auto_cut) {
    st->insert_or_assign("generated_d_cut", d_cut);
    warnings.push_back("sediment_inflow.d_cut = \"auto\": " + num(d_cut) + " m, where the Rouse number w_s / (0.41 u*) is " +
                       num((*st)["auto_rouse"].value_or(0.05)) + " with u* = " + num(u_star) + " m/s of the inflow");
  }
  st->insert_or_assign("generated_injectors", std::move(gen_injectors));
  if (made_particles) st->insert_or_assign("generated_particles", true);
  else if (!made_material.empty()) st->insert_or_assign("generated_material", toml::array{made_material});
  return warnings;
}

}  // namespace turbid
