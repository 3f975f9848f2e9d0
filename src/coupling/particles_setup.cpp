#include "coupling/particles_setup.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <variant>

#include "core/config_reader.hpp"
#include "coupling/fluid_forces.hpp"
#include "coupling/kernel_filter.hpp"
#include "coupling/sgs_dispersion.hpp"
#include "flow/operators.hpp"
#include "sediment/settling.hpp"

namespace turbid {

namespace {

// The drag laws that read the particles' volume fraction around each particle.
bool voidage_dependent_drag(const std::string& drag) {
  return drag == "gidaspow" || drag == "wen_yu" || drag == "di_felice" || drag == "beetstra";
}

// Warnings (rank 0, on stderr) where the force laws are used outside the range they were made
// for, judged before the run from each injector: the Reynolds number of its largest particles
// settling at their terminal velocity in still water (Schiller-Naumann), and the solid fraction
// its count places in its region.
void warn_outside_validity(const FlowParticles& fp, const Config& c) {
  int initialised = 0, rank = 0;
  MPI_Initialized(&initialised);
  if (initialised) MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0 || fp.coupling == "none") return;
  const Vec3 g = fp.dem.settings.gravity;
  const FluidProperties water{c.density, c.nu * c.density, norm(g)};
  auto warn = [](const char* text) { std::fprintf(stderr, "warning: %s\n", text); };
  char b[600];
  for (size_t k = 0; k < fp.dem.injectors.size(); ++k) {
    const InjectorSpec& j = fp.dem.injectors[k];
    const double d = max_diameter(j.size);
    const double wt = SchillerNaumann{}.terminal_velocity({d, j.density}, water);
    const double re = wt * d / c.nu;
    const char* drag = fp.drag.c_str();
    auto re_above = [&](const char* key, const char* value, double limit, const char* instead) {
      if (re <= limit) return;
      std::snprintf(b, sizeof b,
                    "particles.%s = \"%s\" holds for particle Reynolds numbers up to %g; the largest particles of "
                    "particles.injection[%zu] (d = %.4g m, %.4g kg/m3) settle at Re_p = %.3g (terminal velocity %.3g m/s, "
                    "Schiller-Naumann)%s",
                    key, value, limit, k, d, j.density, re, wt, instead);
      warn(b);
    };
    if (fp.drag == "stokes") re_above("drag", drag, 1.0, ": use \"schiller_naumann\"");
    if (fp.drag == "beetstra") re_above("drag", drag, 1000.0, ": the fit is extrapolated beyond its data");
    if (fp.lift == "saffman_mei") re_above("lift", "saffman_mei", 100.0, ": Mei's correction is extrapolated beyond its fit");
    // The solid fraction a count injector of a packing's worth of particles (100 or more) places
    // in its region (the centres' box widened by a diameter; a patch has no volume).
    const Vec3 size = j.hi - j.lo;
    if (j.count < 100 || size.x <= 0 || size.y <= 0 || size.z <= 0) continue;
    Rng rng(j.seed);
    double d3 = 0;
    for (int n = 0; n < 1000; ++n) d3 += std::pow(sample_diameter(j.size, rng), 3) / 1000;
    const double dp = std::cbrt(j.parcel) * d;
    const double phi =
        double(j.count) * j.parcel * std::numbers::pi / 6 * d3 / ((size.x + dp) * (size.y + dp) * (size.z + dp));
    auto phi_above = [&](double limit, const char* range, const char* instead) {
      if (phi <= limit) return;
      std::snprintf(b, sizeof b,
                    "particles.drag = \"%s\" is a law for %s; particles.injection[%zu] places a solid fraction of "
                    "%.3g in its region: use %s",
                    drag, range, k, phi, instead);
      warn(b);
    };
    if (!voidage_dependent_drag(fp.drag))
      phi_above(0.05,
                "an isolated particle (solid fractions up to 0.05, where the neighbours' hindrance, eps^-3.65 in Wen & "
                "Yu, stays under 20 %)",
                "\"gidaspow\", \"di_felice\", \"wen_yu\" or \"beetstra\", which read the fluid fraction");
    if (fp.drag == "wen_yu")
      phi_above(0.2, "fluid fractions above 0.8 (solid fractions up to 0.2)", "\"gidaspow\" (Ergun below 0.8) or \"beetstra\"");
  }
}

}  // namespace

FlowParticles read_flow_particles(toml::table& doc, const Config& c) {
  FlowParticles fp;
  TableReader root(doc, "");
  TableReader d = root.table("particles");
  DemSettings& s = fp.dem.settings;
  s.box_lo = {0, 0, 0};
  s.box_hi = {c.lx, c.ly, c.lz};
  for (int f = 0; f < kFaces; ++f) {
    const FaceType t = c.faces[f].type;
    s.face_is_wall[static_cast<size_t>(f)] =
        c.faces[f].particles.empty() ? t == FaceType::Wall || t == FaceType::FreeSlip : c.faces[f].particles == "wall";
  }
  const auto g = gravity_vector(c);
  s.gravity = {g[0], g[1], g[2]};
  fp.coupling = d.choice("coupling", "none", {"none", "one_way", "two_way", "four_way"});
  if (!c.solve_fluid && fp.coupling != "none")
    d.fail("coupling", "is \"" + fp.coupling + "\", but fluid.solve = false: there is no water to couple to (\"none\")");
  // One- and two-way coupling leave out the collisions between particles (walls stay).
  s.particle_contacts = fp.coupling == "none" || fp.coupling == "four_way";
  fp.drag = d.choice("drag", "schiller_naumann", {"schiller_naumann", "stokes", "gidaspow", "wen_yu", "di_felice", "beetstra"});
  fp.added_mass = d.real("added_mass", 0.5, Range::closed(0.0, 1.0));
  fp.lift = d.choice("lift", "none", {"none", "saffman_mei"});
  fp.fluid_acceleration = d.boolean("fluid_acceleration", false);
  const std::string update = d.choice("fluid_force_update", "auto", {"auto", "dem_step", "fluid_step"});
  s.fluid_every_step = update != "fluid_step";
  fp.fluid_hold_below = update == "auto" ? kFluidForceHoldBelow : 0.0;
  fp.bed_drag = d.choice("bed_drag", "free", {"free", "plug"});
  if (fp.bed_drag == "plug") {
    if (fp.coupling == "none") d.fail("bed_drag", "is \"plug\", but coupling = \"none\": the plug force is the water's");
    // The particle-free flow's hydraulic diameter by default from the channel's cross-section
    // normal to x and its no-slip walls, 4 A / P.
    double wetted = 0.0;
    for (int f = 2; f < 6; ++f)
      if (c.faces[f].type == FaceType::Wall) wetted += f < 4 ? c.lz : c.ly;
    if (wetted > 0) fp.plug.hydraulic_diameter = d.real("plug_hydraulic_diameter", 4 * c.ly * c.lz / wetted, Range::positive());
    else if (!d.has("plug_hydraulic_diameter"))
      d.fail("bed_drag", "is \"plug\" in a domain without no-slip walls across x: give plug_hydraulic_diameter [m]");
    else fp.plug.hydraulic_diameter = d.real("plug_hydraulic_diameter", 1.0, Range::positive());
    fp.plug.voidage = d.real("plug_voidage", 0.4, Range{0.0, 1.0, false, false});
  }
  if (const toml::node* n = d.raw().get("sgs_dispersion"); n && n->is_boolean())
    d.fail("sgs_dispersion", std::string("is ") + (n->value_or(false) ? "true" : "false") +
                                 ", and takes \"none\", \"white\" (a new draw each fluid step: what true was) or "
                                 "\"langevin\" (a draw with memory, the Lagrangian time scale)");
  fp.sgs_dispersion = d.choice("sgs_dispersion", "none", {"none", "white", "langevin"});
  if (fp.sgs_dispersion != "none" && fp.coupling == "none")
    d.fail("sgs_dispersion", "is \"" + fp.sgs_dispersion +
                                 "\", but coupling = \"none\": the sub-grid velocity acts through the drag (couple the "
                                 "particles, or \"none\")");
  fp.sgs_time_scale = d.real("sgs_time_scale", 0.635, Range{0.0, 10.0, true, false});
  fp.sgs_crossing = d.real("sgs_crossing", 1.0, Range::closed(0.0, 10.0));
  const double extent = std::min({c.lx, c.ly, c.nz > 1 ? c.lz : c.lx});
  fp.kernel_width = d.real("kernel_width", 0.0, Range::closed(0.0, extent));
  fp.volume_filtered = d.boolean("volume_filtered", false);
  if (fp.volume_filtered && fp.coupling != "two_way" && fp.coupling != "four_way")
    d.fail("volume_filtered", "needs coupling = \"two_way\" or \"four_way\" (the water must feel the particles), not \"" +
                                  fp.coupling + "\"");
  const bool join = d.boolean("join_bed", true);
  s.dt = d.real("dt", 0.0, Range::nonnegative());
  fp.dem.t_end = c.t_end;
  fp.body_force = {c.body_force[0], c.body_force[1], c.body_force[2]};
  // Injectors at an inflow patch (mode = "inflow", face = "x_lo", ...): a patch injector over the
  // face's inflow patch, a hair inside the domain, moving into it at the patch's inflow speed
  // (each particle's centre then goes one radius further in: InjectorSpec::inset).
  if (d.has("injection"))
    for (TableReader& t : d.tables("injection")) {
      const toml::node* mode = t.raw().get("mode");
      if (!mode || mode->value_or(std::string()) != "inflow") continue;
      const std::string face = t.choice("face", "x_lo", {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"});
      int f = 0;
      while (face_name(f) != face) ++f;
      const Patch* patch = nullptr;
      for (const Patch& p : c.faces[f].patches)
        if (p.type == FaceType::Inflow && !patch) patch = &p;
      if (!patch) t.fail("face", "boundary." + face + " has no inflow patch (type = \"inflow\" or a [[boundary." + face + ".patch]])");
      const int axis = f / 2, ta = axis == 0 ? 1 : 0, tb = axis == 2 ? 1 : 2;
      const double length[3] = {c.lx, c.ly, c.lz};
      std::array<double, 3> lo{}, hi{}, vel{};
      lo[ta] = std::max(0.0, patch->a[0]);
      hi[ta] = std::min(length[ta], patch->a[1]);
      lo[tb] = std::max(0.0, patch->b[0]);
      hi[tb] = std::min(length[tb], patch->b[1]);
      lo[axis] = hi[axis] = f % 2 == 0 ? 1e-9 * length[axis] : (1 - 1e-9) * length[axis];
      vel[axis] = f % 2 == 0 ? patch->velocity : -patch->velocity;
      // Given (a resolved configuration has them), they must be the patch's.
      const std::pair<const char*, std::array<double, 3>> keys[3] = {{"min", lo}, {"max", hi}, {"velocity", vel}};
      for (const auto& [key, value] : keys) {
        if (t.has(key) && t.reals(key, {}, 3) != std::vector<double>(value.begin(), value.end()))
          t.fail(key, "an inflow injector takes it from the inflow patch of boundary." + face + " (leave it out)");
        t.raw().insert_or_assign(key, toml::array{value[0], value[1], value[2]});
      }
    }
  read_dem_models(d, fp.dem);
  if (fp.coupling == "two_way" || fp.coupling == "four_way" || (fp.coupling == "one_way" && voidage_dependent_drag(fp.drag))) {
    // The transfer to the grid puts a particle's force (and volume) on the 8 nodes around its
    // centre: a particle larger than a cell would load a few nodes with more than they hold.
    const std::vector<double> yf =
        c.stretching == "faces" ? c.y_faces : stretched_faces(c.stretching, c.ny, c.ly, c.stretch_beta);
    // A wider kernel (kernel_width) spreads it further: diameters up to the kernel's width.
    double h = std::min(c.lx / c.nx, c.nz > 1 ? c.lz / c.nz : c.lx / c.nx);
    for (int j = 0; j < c.ny; ++j) h = std::min(h, yf[size_t(j + 1)] - yf[size_t(j)]);
    auto injectors = d.tables("injection");
    for (size_t k = 0; k < fp.dem.injectors.size(); ++k) {
      const InjectorSpec& j = fp.dem.injectors[k];
      const double dp = Injector(j).max_simulated_diameter();
      if (dp > std::max(h, fp.kernel_width)) {
        char b[500];
        if (fp.kernel_width > h)
          std::snprintf(b, sizeof b,
                        "a particle of %.4g m (simulated diameter, parcel included) is wider than the transfer "
                        "kernel, particles.kernel_width = %.4g m; allowed: diameters <= %.4g m (a wider "
                        "particles.kernel_width, smaller particles or parcels)",
                        dp, fp.kernel_width, fp.kernel_width);
        else
          std::snprintf(b, sizeof b,
                        "a particle of %.4g m (simulated diameter, parcel included) is larger than the smallest cell, "
                        "%.4g m; the transfer to the grid (two-way reaction, volume fraction) spreads a particle over "
                        "the 8 nodes around its centre, which needs diameters <= the cell size: use smaller particles or parcels, a coarser grid, or "
                        "a particles.kernel_width of at least the diameter",
                        dp, h);
        injectors[k].fail(j.parcel_diameter > 0                     ? "parcel_diameter"
                          : std::holds_alternative<FixedSize>(j.size) ? "diameter"
                                                                      : "d_max",
                          b);
      }
    }
  }
  d.finish();
  fp.join_bed = join && !fp.dem.injectors.empty() && fp.coupling != "none" &&
                std::any_of(c.scalars.begin(), c.scalars.end(), [](const ScalarConfig& sc) { return sc.erosion; });
  dem_time_step(fp.dem, "particles.dt");
  warn_outside_validity(fp, c);
  return fp;
}

void particle_process_grid(const FlowParticles& fp, const Grid& g, const Config& c, int size, int& px, int& pz) {
  int ax = 0, az = 0;
  auto_process_grid(g, size, ax, az);
  // The ranks whose blocks (x and z extents, the fluid's split) meet some injection region.
  auto sharing = [&](int x, int z) {
    std::vector<int> xs, xn, zs, zn;
    split_evenly(g.nx, x, xs, xn);
    split_evenly(g.nz, z, zs, zn);
    int n = 0;
    for (int i = 0; i < x; ++i)
      for (int k = 0; k < z; ++k) {
        const double x0 = xs[size_t(i)] * g.dx, x1 = (xs[size_t(i)] + xn[size_t(i)]) * g.dx;
        const double z0 = zs[size_t(k)] * g.dz, z1 = (zs[size_t(k)] + zn[size_t(k)]) * g.dz;
        for (const InjectorSpec& j : fp.dem.injectors)
          if (j.lo.x <= x1 && j.hi.x >= x0 && j.lo.z <= z1 && j.hi.z >= z0) {
            ++n;
            break;
          }
      }
    return n;
  };
  int best = -1;
  px = ax;
  pz = az;
  for (int x = size; x >= 1; --x) {
    if (size % x) continue;
    int tx = x, tz = size / x;
    if (!resolve_process_grid(g, size, tx, tz).empty() || !check_particle_halo(fp, g, c, tx, tz).empty()) continue;
    const int n = sharing(tx, tz);
    if (n > best || (n == best && tx == ax && tz == az)) {
      best = n;
      px = tx;
      pz = tz;
    }
  }
  if (best < 0) px = pz = 0;  // none fits: the flow's own choice reports why
}

std::string check_particle_halo(const FlowParticles& fp, const Grid& g, const Config& c, int px, int pz) {
  const double cutoff = fp.dem.d_max + fp.dem.settings.skin;
  char b[400];
  for (int axis : {0, 2}) {
    const int parts = axis == 0 ? px : pz;
    const bool periodic = c.periodic(axis);
    if (parts == 1 && !periodic) continue;
    const int n = axis == 0 ? g.nx : g.nz;
    const double h = axis == 0 ? g.dx : g.dz;
    const double narrowest = (n / parts) * h;  // split_evenly: the shortest block has n / parts cells
    const double need = parts == 1 ? 2 * cutoff : cutoff;
    if (narrowest < need) {
      std::snprintf(b, sizeof b,
                    "the blocks along %s (%d rank(s)%s) are %.4g m wide, narrower than the particles' halo needs: "
                    "%.4g m (%sthe largest diameter %.4g m plus the skin %.4g m); use fewer ranks along %s or smaller "
                    "particles",
                    axis == 0 ? "x" : "z", parts, periodic ? ", periodic" : "", narrowest, need,
                    parts == 1 ? "twice " : "", fp.dem.d_max, fp.dem.settings.skin, axis == 0 ? "x" : "z");
      return b;
    }
  }
  return "";
}

ParticleSystem::~ParticleSystem() {
  dem.reset();
  if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
}

std::unique_ptr<ParticleSystem> make_flow_particles(const FlowParticles& fp, const Decomp& d, const Grid& g) {
  auto ps = std::make_unique<ParticleSystem>();
  ps->setup = fp;
  // Its own communicator: particle messages never meet the fluid's halo exchanges.
  MPI_Comm_dup(d.comm, &ps->comm);
  std::vector<double> xe, ze;
  for (int c = 0; c < d.px; ++c) xe.push_back(d.x_start[static_cast<size_t>(c)] * g.dx);
  xe.push_back(g.lx);
  for (int c = 0; c < d.pz; ++c) ze.push_back(d.z_start[static_cast<size_t>(c)] * g.dz);
  ze.push_back(g.lz);
  const DemSettings& s = fp.dem.settings;
  DemPartition part = make_partition(ps->comm, s.box_lo, s.box_hi, std::move(xe), std::move(ze), d.periodic_x,
                                     d.periodic_z);
  ps->dem = std::make_unique<DemSystem>(std::move(part), s);
  for (const InjectorSpec& j : fp.dem.injectors) ps->dem->add_injector(j);
  ps->kernel_variance = kernel_filter_variance(fp.kernel_width);
  if (fp.join_bed) {  // the real sizes the injectors can bring
    double lo = 1e300, hi = 0;
    for (const InjectorSpec& j : fp.dem.injectors) {
      lo = std::min(lo, min_diameter(j.size));
      hi = std::max(hi, max_diameter(j.size));
    }
    ps->bed = make_shared_bed(lo, hi);
  }
  return ps;
}

void couple_to_fluid(ParticleSystem& ps, const Grid& g, const Decomp& d, const FlowState& st, double rho, double mu) {
  if (ps.setup.coupling == "none") return;
  FluidAtParticles f;
  f.grid = &g;
  f.decomp = &d;
  f.u = &st.u;
  f.v = &st.v;
  f.w = &st.w;
  if (ps.setup.sgs_dispersion != "none") {
    f.nu_t = &st.nu_t;
    f.step = &st.step;
    f.sgs_langevin = ps.setup.sgs_dispersion == "langevin";
  }
  f.rho = rho;
  f.mu = mu;
  f.gravity = ps.setup.dem.settings.gravity;
  f.added_mass = ps.setup.added_mass;
  f.hold_below = ps.setup.fluid_hold_below;
  if (ps.setup.drag == "stokes") f.drag = StokesDrag{};
  if (ps.setup.drag == "wen_yu") f.drag = WenYuDrag{};
  if (ps.setup.drag == "di_felice") f.drag = DiFeliceDrag{};
  if (ps.setup.drag == "gidaspow") f.drag = GidaspowDrag{};
  if (ps.setup.drag == "beetstra") f.drag = BeetstraDrag{};
  const bool dense_drag = voidage_dependent_drag(ps.setup.drag);
  FluidKinematics& kin = ps.kinematics;
  kin.u = &st.u;
  kin.v = &st.v;
  kin.w = &st.w;
  kin.time = &st.time;
  kin.vorticity_on = ps.setup.lift != "none";
  kin.acceleration_on = ps.setup.fluid_acceleration;
  allocate_fluid_kinematics(kin, g, d);
  if (ps.setup.lift == "saffman_mei") f.lift = SaffmanMeiLift{};
  if (kin.vorticity_on) f.vorticity = kin.vorticity;
  if (kin.acceleration_on) f.fluid_acceleration = kin.acceleration;
  if (dense_drag || ps.setup.volume_filtered) {
    ps.dense = true;
    ps.eps_p = Field(d.nxl, g.ny, d.nzl, g.ng);
    if (dense_drag) f.volume_fraction = &ps.eps_p;
  }
  if (ps.setup.volume_filtered) {
    FluidFraction& ff = ps.fraction;
    for (Field* q : {&ff.u, &ff.v, &ff.w, &ff.rate, &ps.eps_p_end, &ps.grad_p[0], &ps.grad_p[1], &ps.grad_p[2]})
      *q = Field(d.nxl, g.ny, d.nzl, g.ng);
    for (Field* q : {&ff.u, &ff.v, &ff.w}) q->fill(1.0);
    f.grad_p = ps.grad_p;
    f.body_force = ps.setup.body_force;
  }
  DemSystem::ReactionHook reaction;
  if (ps.setup.coupling == "two_way" || ps.setup.coupling == "four_way") {
    ps.two_way = true;
    for (Field* s : {&ps.su, &ps.sv, &ps.sw}) *s = Field(d.nxl, g.ny, d.nzl, g.ng);
    ParticleSystem* sys = &ps;
    reaction = [f, sys](const ParticleStore& p, const std::vector<Vec3>& impulse) {
      deposit_reaction(f, p, impulse, sys->su, sys->sv, sys->sw);
    };
  }
  if (ps.setup.bed_drag == "plug") {
    // Particles in the bed take the plug force instead of the drag (contacts from the force
    // evaluation that precedes the hook).
    const DemSystem* dem = ps.dem.get();
    const PlugModel plug = ps.setup.plug;
    ps.dem->set_fluid(
        [f, dem, plug](const ParticleStore& p, FluidRelaxation& r) {
          // A particle's place in the bed changes its force: all anew, the plug forces cleared.
          r.refresh_only = false;
          std::fill(r.coupled.begin(), r.coupled.end(), Vec3{});
          fluid_relaxation(f, p, r);
          apply_plug_model(plug, f.rho, f.mu / f.rho, dem->in_contact(), p, r);
        },
        reaction);
  } else {
    ps.dem->set_fluid([f](const ParticleStore& p, FluidRelaxation& r) { fluid_relaxation(f, p, r); }, reaction);
  }
  ps.fluid = f;
}

namespace {
// The fluid fraction the water's equations use: 1 - eps_p, held at or above the floor.
double fluid_fraction(double eps_p) { return std::max(1.0 - eps_p, kFluidFractionFloor); }

// The particles' volume fraction on the cell centres through the transfer kernel, ghosts filled.
void transfer_volume_fraction(ParticleSystem& ps, const Grid& g, const Decomp& d, Field& eps_p) {
  particle_volume_fraction(g, d, ps.dem->particles(), eps_p);
  if (ps.kernel_variance <= 0) return;
  kernel_filter(g, d, NodeLayout::centres, ps.kernel_variance, eps_p, ps.kernel_scratch);
  fill_centre_ghosts(g, d, eps_p);
}
}  // namespace

void start_particle_source(ParticleSystem& ps, const Grid& g, const Decomp& d, const Field& p) {
  if (ps.dense) {
    // The particles have not moved since the end of the last step's DEM advance: its fraction,
    // formed there from the same particles in the same order, is this start's.
    if (ps.eps_p_end_step == ps.dem->steps()) std::copy(ps.eps_p_end.a.begin(), ps.eps_p_end.a.end(), ps.eps_p.a.begin());
    else transfer_volume_fraction(ps, g, d, ps.eps_p);
  }
  update_fluid_kinematics(ps.kinematics, g, d);
  if (ps.setup.volume_filtered) {
    // grad p / eps at the cell centres: central differences inside the domain, one-sided in the
    // cells next to a wall or an open face (their ghosts hold no pressure condition).
    const bool west = !d.periodic_x && d.owns_west_boundary(), east = !d.periodic_x && d.owns_east_boundary();
    const bool south = !d.periodic_z && d.owns_south_boundary(), north = !d.periodic_z && d.owns_north_boundary();
    auto diff = [](double lo, double mid, double hi, bool no_lo, bool no_hi, double h) {
      if (no_lo && no_hi) return 0.0;
      if (no_lo) return (hi - mid) / h;
      if (no_hi) return (mid - lo) / h;
      return (hi - lo) / (2.0 * h);
    };
    for (int k = 0; k < d.nzl; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < d.nxl; ++i) {
          const double inv_eps = 1.0 / fluid_fraction(ps.eps_p(i, j, k));
          ps.grad_p[0](i, j, k) =
              inv_eps * diff(p(i - 1, j, k), p(i, j, k), p(i + 1, j, k), west && i == 0, east && i == d.nxl - 1, g.dx);
          // y: the centres are unevenly spaced on a stretched grid; differences over the spacing.
          double gy = 0.0;
          if (j > 0 && j < g.ny - 1) gy = (p(i, j + 1, k) - p(i, j - 1, k)) / (g.yc[j + 1] - g.yc[j - 1]);
          else if (j == 0 && g.ny > 1) gy = (p(i, 1, k) - p(i, 0, k)) / (g.yc[1] - g.yc[0]);
          else if (g.ny > 1) gy = (p(i, j, k) - p(i, j - 1, k)) / (g.yc[j] - g.yc[j - 1]);
          ps.grad_p[1](i, j, k) = inv_eps * gy;
          ps.grad_p[2](i, j, k) =
              g.nz > 1 ? inv_eps * diff(p(i, j, k - 1), p(i, j, k), p(i, j, k + 1), south && k == 0, north && k == d.nzl - 1, g.dz)
                       : 0.0;
        }
    for (Field& q : ps.grad_p) fill_centre_ghosts(g, d, q);
  }
  if (!ps.two_way) return;
  for (Field* s : {&ps.su, &ps.sv, &ps.sw}) std::fill(s->a.begin(), s->a.end(), 0.0);
}

void finish_particle_source(ParticleSystem& ps, const Grid& g, const Decomp& d, double rho, double dt) {
  if (ps.setup.sgs_dispersion == "langevin")
    advance_langevin(ps.fluid, {ps.setup.sgs_time_scale, ps.setup.sgs_crossing}, ps.dem->particles(), dt);
  if (!ps.two_way) return;
  for (Field* s : {&ps.su, &ps.sv, &ps.sw}) reverse_halo_sum(d, *s);
  if (ps.setup.volume_filtered) {
    // The fluid fraction at the end of the step (the DEM has moved the particles there), on the
    // velocity nodes (the mean of the two centres beside a node; 1 on the domain's boundary
    // faces: an inflow's velocity is superficial), and its rate of change over the step.
    transfer_volume_fraction(ps, g, d, ps.eps_p_end);
    ps.eps_p_end_step = ps.dem->steps();
    FluidFraction& ff = ps.fraction;
    const Field& e = ps.eps_p_end;
    const int ng = g.ng;
    const bool west = !d.periodic_x && d.owns_west_boundary(), east = !d.periodic_x && d.owns_east_boundary();
    const bool south = !d.periodic_z && d.owns_south_boundary(), north = !d.periodic_z && d.owns_north_boundary();
    long floored = 0;
    for (int k = -ng; k < d.nzl + ng - 1; ++k)
      for (int j = -ng; j < g.ny + ng - 1; ++j)
        for (int i = -ng; i < d.nxl + ng - 1; ++i) {
          const double c = e(i, j, k);
          ff.u(i, j, k) = fluid_fraction(0.5 * (c + e(i + 1, j, k)));
          ff.v(i, j, k) = fluid_fraction(0.5 * (c + e(i, j + 1, k)));
          ff.w(i, j, k) = g.nz > 1 ? fluid_fraction(0.5 * (c + e(i, j, k + 1))) : 1.0;
          if (i >= 0 && i < d.nxl && j >= 0 && j < g.ny && k >= 0 && k < d.nzl) {
            ff.rate(i, j, k) = -(c - ps.eps_p(i, j, k)) / dt;
            floored += 1.0 - c < kFluidFractionFloor;
          }
        }
    for (int k = -ng; k < d.nzl + ng; ++k)
      for (int i = -ng; i < d.nxl + ng; ++i) {
        ff.v(i, -1, k) = 1.0;
        ff.v(i, g.ny - 1, k) = 1.0;
      }
    for (int k = -ng; k < d.nzl + ng; ++k)
      for (int j = -ng; j < g.ny + ng; ++j) {
        if (west) ff.u(-1, j, k) = 1.0;
        if (east) ff.u(d.nxl - 1, j, k) = 1.0;
      }
    for (int j = -ng; j < g.ny + ng; ++j)
      for (int i = -ng; i < d.nxl + ng; ++i) {
        if (south) ff.w(i, j, -1) = 1.0;
        if (north) ff.w(i, j, d.nzl - 1) = 1.0;
      }
    ps.floored_cells = std::max(ps.floored_cells, static_cast<long>(global_sum(d, static_cast<double>(floored))));
  }
  const double area_xz = g.dx * g.dz;
  for (int k = 0; k < d.nzl; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const double cu = 1.0 / (rho * area_xz * g.dyf[j] * dt);  // u, w nodes: cell height
      const double cv = j < g.ny - 1 ? 1.0 / (rho * area_xz * g.dyc[j] * dt) : 0.0;  // v: between centres
      for (int i = 0; i < d.nxl; ++i) {
        ps.su(i, j, k) *= cu;
        ps.sv(i, j, k) *= cv;
        ps.sw(i, j, k) *= cu;
      }
    }
  if (ps.kernel_variance > 0) {  // the force per unit volume of each node, smoothed conservatively
    kernel_filter(g, d, NodeLayout::x_faces, ps.kernel_variance, ps.su, ps.kernel_scratch);
    kernel_filter(g, d, NodeLayout::y_faces, ps.kernel_variance, ps.sv, ps.kernel_scratch);
    if (g.nz > 1) kernel_filter(g, d, NodeLayout::z_faces, ps.kernel_variance, ps.sw, ps.kernel_scratch);
  }
  if (ps.setup.volume_filtered)  // per unit mass of the water in the node's volume
    for (int k = 0; k < d.nzl; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < d.nxl; ++i) {
          ps.su(i, j, k) /= ps.fraction.u(i, j, k);
          ps.sv(i, j, k) /= ps.fraction.v(i, j, k);
          ps.sw(i, j, k) /= ps.fraction.w(i, j, k);
        }
  for (Field* s : {&ps.su, &ps.sv, &ps.sw}) exchange_halo(d, *s);  // ghosts for the output's averages
}

double particle_dt_limit(const DemSystem& dem, const Grid& g) {
  const ParticleStore& p = dem.particles();
  double vmax = 0;
  for (size_t i = 0; i < p.n_local; ++i)
    vmax = std::max({vmax, std::abs(p.vel[i].x), std::abs(p.vel[i].y), std::abs(p.vel[i].z)});
  MPI_Allreduce(MPI_IN_PLACE, &vmax, 1, MPI_DOUBLE, MPI_MAX, dem.partition().comm);
  double h = std::min(g.dx, *std::min_element(g.dyf.v.begin() + g.ng, g.dyf.v.end() - g.ng));
  if (g.nz > 1) h = std::min(h, g.dz);
  return vmax > 0 ? 0.5 * h / vmax : std::numeric_limits<double>::infinity();
}

double exchange_dt_limit(ParticleSystem& ps, const Grid& g, const Decomp& d, double rho) {
  if (!ps.two_way) return std::numeric_limits<double>::infinity();
  const ParticleStore& p = ps.dem->particles();
  const FluidRelaxation& r = ps.dem->fluid();
  if (ps.scratch.a.empty()) ps.scratch = Field(d.nxl, g.ny, d.nzl, g.ng);
  const bool ready = r.rate.size() == p.n_local;  // the DEM has evaluated the fluid's forces
  particle_density(
      g, d, p,
      [&](size_t i) {
        const double inertia = r.inertia.size() == p.n_local ? r.inertia[i] : 1.0;
        return ready ? p.mass(i) * r.rate[i] / inertia : 0.0;
      },
      ps.scratch);
  double k_max = 0.0;
  for (int k = 0; k < d.nzl; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < d.nxl; ++i) {
        const double eps = ps.setup.volume_filtered ? fluid_fraction(ps.eps_p(i, j, k)) : 1.0;
        k_max = std::max(k_max, ps.scratch(i, j, k) / (rho * eps));
      }
  k_max = global_max(d, k_max);
  return k_max > 0 ? 1.0 / k_max : std::numeric_limits<double>::infinity();
}

}  // namespace turbid
