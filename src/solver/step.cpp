// One time step of the flow, top to bottom (DESIGN.md, "time loop"):
//   1. convective outflow boundary values for the step, flux-balanced against the inflow
//   2. three stages of the strong-stability-preserving RK3 of Shu & Osher (1988),
//        u(1) = u^n + dt F(u^n)
//        u(2) = 3/4 u^n + 1/4 (u(1) + dt F(u(1)))
//        u^{n+1} = 1/3 u^n + 2/3 (u(2) + dt F(u(2)))
//      each stage: (SGS viscosity and diffusivity, and the hindered-settling factors, first stage
//      only) -> mixture density -> (bed shear velocity and erosion fluxes) -> momentum and
//      scalar tendencies with deposition and erosion at the bed (the scalars' stage values
//      written by their sweep; with one scalar at a time, formed with the momentum plane by
//      plane) -> stage update of the velocity and deposit maps -> (optional implicit vertical
//      diffusion, backward Euler within the stage) -> projection.
//      Each stage is a convex combination of forward-Euler steps with divergence-free
//      velocities, which keeps the scalars bounded (see scalar_transport.hpp) and the projected
//      velocity divergence-free; the scheme is third-order for the ODE part and as accurate as
//      the low-storage RK3 of Wray with a projection per sub-step for the flow.
//   3. pressure for output, time and step counters.
#include <algorithm>
#include <cmath>

#include "solver/simulation.hpp"
#include "flow/outflow.hpp"
#include "flow/projection.hpp"
#include "sediment/bed_exchange.hpp"
#include "sediment/schmidt.hpp"

namespace turbid {

namespace {

constexpr double kStageA[3] = {0.0, 0.75, 1.0 / 3.0};        // weight of u^n
constexpr double kStageB[3] = {1.0, 0.25, 2.0 / 3.0};        // weight of the Euler step
constexpr double kBudgetWeight[3] = {1.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0};  // weight of each stage's F in u^{n+1}

// Solves (I - beta_dt D) x = x in one column, D x_j = invh_j [G_{j+1}(x_{j+1}-x_j) - G_j (x_j-x_{j-1})]
// with ghosts x_{-1} = sig_lo x_0 + b_lo and x_m = sig_hi x_{m-1} + b_hi (b: 2 U of a moving
// wall). x is strided.
void implicit_column(int m, const double* G, const double* invh, double sig_lo, double sig_hi, double b_lo,
                     double b_hi, double beta_dt, double* x, std::ptrdiff_t stride, std::vector<double>& cp,
                     std::vector<double>& dp) {
  cp.resize(m);
  dp.resize(m);
  for (int j = 0; j < m; ++j) {
    const double lo = -beta_dt * invh[j] * G[j], up = -beta_dt * invh[j] * G[j + 1];
    double diag = 1.0 - lo - up;
    double a = lo, c = up, rhs = x[j * stride];
    if (j == 0) {
      diag += lo * sig_lo;
      rhs -= lo * b_lo;
      a = 0.0;
    }
    if (j == m - 1) {
      diag += up * sig_hi;
      rhs -= up * b_hi;
      c = 0.0;
    }
    const double denom = diag - (j > 0 ? a * cp[j - 1] : 0.0);
    cp[j] = c / denom;
    dp[j] = (rhs - (j > 0 ? a * dp[j - 1] : 0.0)) / denom;
  }
  for (int j = m - 1; j >= 0; --j) {
    x[j * stride] = dp[j] - (j < m - 1 ? cp[j] * x[(j + 1) * stride] : 0.0);
  }
}

// Whether the step forms the field alpha_sgs (scalar_sgs_diffusivity).
bool forms_dynamic_alpha(const Simulation& sim) {
  return !sim.momentum.constant_viscosity && !sim.st.c.empty() && sim.dynamic_schmidt;
}

void implicit_vertical_diffusion(Simulation& sim, double beta_dt) {
  const Grid& g = sim.grid;
  const Extents& e = sim.ext;
  FlowState& st = sim.st;
  const Field& nt = st.nu_t;
  const double nu = sim.cfg.nu;
  const int ny = g.ny;
  const double sb = sim.cfg.faces[2].type == FaceType::FreeSlip ? 1.0 : -1.0;
  const double stp = sim.cfg.faces[3].type == FaceType::FreeSlip ? 1.0 : -1.0;
  std::vector<double> G(ny + 1), invh(ny), cp, dp;
  // Moving bed or lid: ghost = 2 U_wall - interior for the tangential components (u, w).
  auto wall_offset = [&](int face, int comp) {
    return sim.cfg.faces[face].type == FaceType::Wall ? 2.0 * sim.cfg.faces[face].wall_velocity[comp] : 0.0;
  };
  const double b_lo[2] = {wall_offset(2, 0), wall_offset(2, 2)}, b_hi[2] = {wall_offset(3, 0), wall_offset(3, 2)};
  for (int j = 0; j < ny; ++j) invh[j] = 1.0 / g.dyf[j];
  // u (at x faces) and w (at z faces): viscosity on the (x,y) and (y,z) edges.
  for (int comp = 0; comp < 2; ++comp) {
    if (comp == 1 && e.two_d) break;
    Field& q = comp == 0 ? st.u : st.w;
    const int iend = comp == 0 ? e.u_end : e.nx, kend = comp == 0 ? e.nz : e.w_end;
    for (int k = 0; k < kend; ++k)
      for (int i = 0; i < iend; ++i) {
        for (int j = -1; j < ny; ++j) {
          const double ne = comp == 0 ? 0.25 * (nt(i, j, k) + nt(i + 1, j, k) + nt(i, j + 1, k) + nt(i + 1, j + 1, k))
                                      : 0.25 * (nt(i, j, k) + nt(i, j + 1, k) + nt(i, j, k + 1) + nt(i, j + 1, k + 1));
          G[j + 1] = (nu + ne) / g.dyc[j];
        }
        implicit_column(ny, G.data(), invh.data(), sb, stp, b_lo[comp], b_hi[comp], beta_dt, &q(i, 0, k), q.sy, cp, dp);
      }
  }
  // v (at y faces j = 0..ny-2): 2 nu dv/dy at the cell centres, v = 0 on bed and top.
  {
    const int m = ny - 1;
    std::vector<double> Gv(m + 1), invhv(m);
    for (int j = 0; j < m; ++j) invhv[j] = 1.0 / g.dyc[j];
    for (int k = 0; k < e.nz; ++k)
      for (int i = 0; i < e.nx; ++i) {
        for (int j = 0; j <= m; ++j) Gv[j] = 2.0 * (nu + nt(i, j, k)) / g.dyf[j];
        implicit_column(m, Gv.data(), invhv.data(), 0.0, 0.0, 0.0, 0.0, beta_dt, &st.v(i, 0, k), st.v.sy, cp, dp);
      }
  }
  // scalars: zero diffusive flux through bed and top (deposition and erosion stay explicit).
  const SgsDiffusivity sgs = scalar_sgs_diffusivity(sim);
  const Field& al = *sgs.field;
  const double half_al = 0.5 * sgs.scale;
  for (size_t s = 0; s < st.c.size(); ++s) {
    const double kap = sim.scalars[s].diffusivity;
    Field& c = st.c[s];
    for (int k = 0; k < e.nz; ++k)
      for (int i = 0; i < e.nx; ++i) {
        G[0] = 0.0;
        G[ny] = 0.0;
        for (int j = 0; j < ny - 1; ++j) G[j + 1] = (kap + half_al * (al(i, j, k) + al(i, j + 1, k))) / g.dyc[j];
        implicit_column(ny, G.data(), invh.data(), 1.0, 1.0, 0.0, 0.0, beta_dt, &c(i, 0, k), c.sy, cp, dp);
      }
  }
}

// fu, fv, fw += the particles' force per unit mass of water over the updated unknowns.
void add_particle_source(const ParticleSystem& ps, const Extents& e, Field& fu, Field& fv, Field& fw) {
  auto add = [](Field& f, const Field& s, int iend, int jend, int kend) {
    for (int k = 0; k < kend; ++k)
      for (int j = 0; j < jend; ++j) {
        double* q = &f(0, j, k);
        const double* r = &s(0, j, k);
        for (int i = 0; i < iend; ++i) q[i] += r[i];
      }
  };
  add(fu, ps.su, e.u_end, e.ny, e.nz);
  add(fv, ps.sv, e.nx, e.v_end, e.nz);
  if (!e.two_d) add(fw, ps.sw, e.nx, e.ny, e.w_end);
}

// dst = a * start + b * (dst + dt * rhs) over the updated unknowns of one component.
void stage_update(Field& dst, const Field& start, const Field& rhs, double a, double b, double dt, int iend, int jend,
                  int kend) {
  for (int k = 0; k < kend; ++k)
    for (int j = 0; j < jend; ++j) {
      double* q = &dst(0, j, k);
      const double* q0 = &start(0, j, k);
      const double* r = &rhs(0, j, k);
      for (int i = 0; i < iend; ++i) q[i] = a * q0[i] + b * (q[i] + dt * r[i]);
    }
}

// Erosion fluxes of the eroding classes for the current stage (sediment/bed_exchange.hpp).
void erosion_fluxes(Simulation& sim, double dt, bool first_stage) {
  SedimentModel& sed = sim.sediment;
  FlowState& st = sim.st;
  bed_shear_velocity(sim.grid, sim.ext, st.u, st.w, sim.cfg.nu, sed.ustar);
  // The particles at rest are bed too (coupling/shared_bed.hpp), as the DEM advance of this
  // step left them, held over the stages.
  SharedBed* pbed = sim.particles && !sim.particles->bed.diameter.empty() ? &sim.particles->bed : nullptr;
  if (pbed && first_stage) gather_particle_bed(*sim.particles->dem, sim.grid, sim.decomp, sim.cfg.particle_bed_speed, *pbed);
  std::fill(sed.deposit_total.begin(), sed.deposit_total.end(), 0.0);
  for (int s : sed.settling)
    for (std::size_t q = 0; q < sed.deposit_total.size(); ++q) sed.deposit_total[q] += st.deposit[s][q];
  if (pbed)
    for (std::size_t q = 0; q < sed.deposit_total.size(); ++q) sed.deposit_total[q] += pbed->total[q];
  // The deposit's size distribution (straining and hiding of a mixed bed) from the deposit at
  // the start of the step, held over its stages like the SGS viscosity: it changes on the time
  // scale of deposition, not of one step.
  const bool sizes = sed.mixed_bed || (pbed && sed.all_diameters);
  if (sizes && first_stage) {
    std::vector<const std::vector<double>*> deposits;
    std::vector<double> diameters = sed.settling_diameter;
    for (int s : sed.settling) deposits.push_back(&st.deposit[s]);
    if (pbed) {
      diameters.insert(diameters.end(), pbed->diameter.begin(), pbed->diameter.end());
      for (const std::vector<double>& v : pbed->volume) deposits.push_back(&v);
    }
    bed_surface_sizes(diameters, deposits, sed.bed_sizes);
    for (int s : sed.eroding) mixture_factors(sed.erosion_params[s], sed.bed_sizes, sed.bed_mixture_factor[s]);
  }
  for (int s : sed.eroding)
    erosion_flux(sed.erosion_params[s], sed.ustar, st.deposit[s], sed.deposit_total, dt, sed.erosion[s],
                 sizes ? &sed.bed_mixture_factor[s] : nullptr);
}

// The momentum tendencies (sim.fu, fv, fw) and every scalar's stage value, with its boundary
// fluxes added to its budget with the stage's weight.
void momentum_and_scalar_stage(Simulation& sim, const Buoyancy& buoyancy, int stage, double dt, bool wrap_x,
                               bool y_ghosts, PhaseClock& clock) {
  const Grid& g = sim.grid;
  const Extents& e = sim.ext;
  FlowState& st = sim.st;
  SedimentModel& sed = sim.sediment;
  const size_t ns = st.c.size();
  const double a = kStageA[stage], b = kStageB[stage];
  // Each scalar is written straight to its stage value, nothing is copied: the first stage
  // writes c(1) into sim.c0 and swaps it in (c^n stays in sim.c0 for the later stages), which
  // update c in place (the sweep has read each row before it writes it, scalar_transport.hpp).
  const SgsDiffusivity sgs = scalar_sgs_diffusivity(sim);
  std::vector<ScalarSweepItem> items;
  for (size_t s = 0; s < ns; ++s) {
    Field* out = stage == 0 ? &sim.c0[s] : &st.c[s];
    items.push_back({&sim.scalars[s], int(s), &st.c[s], &sim.c0[s], out, bed_exchange(sed, int(s)), wrap_x, y_ghosts,
                     sgs.scale});
  }
  // Momentum and scalar tendencies. Where the scalars are swept one at a time (one scalar, or
  // 2-D planes too wide for more to share the caches, StageSweeps), plane by plane: the
  // momentum tendencies of plane k, then the stage value on plane k of the first scalar, while
  // the planes of u, v, w (and the buoyancy) they share are in cache. Where the sweep goes in
  // bands of rows (3-D planes too wide for all scalars at once), the same with the band's rows
  // of plane k. A scalar written in place is the buoyancy field with one class: its row j of
  // plane k is overwritten only after the momentum tendencies of rows j - 1 and j of plane k
  // have read it, and those of later rows and planes do not read it. Where a group of scalars
  // sweeps whole planes, the momentum tendencies first, in one pass: a group's planes push those
  // of the momentum out of cache between two of its planes (measured on 80 x 75 planes:
  // interleaved, the step was 0.6 % slower with 4 classes and 1 % with 8; RESULTS.md).
  SweepPlan plan;
  plan.cache_bytes = sim.cfg.sweep_cache_kib * 1024.0;
  StageSweeps sweeps(g, e, sim.bnd, st.u, st.v, st.w, *sgs.field, items, StageUpdate{a, b, dt}, plan);
  const bool interleave = ns > 0 && sweeps.shares_planes_with_momentum();
  if (!interleave) {
    momentum_rhs(g, e, sim.momentum, st.u, st.v, st.w, st.nu_t, buoyancy, sim.fu, sim.fv, sim.fw);
    clock.mark(Phase::Momentum);
  }
  for (int p = 0; p < sweeps.pass_count(); ++p) {
    const auto [j0, j1] = sweeps.band_rows(p);
    for (int k = 0; k < e.nz; ++k) {
      if (interleave && sweeps.opens_band(p)) {
        momentum_rhs(g, e, sim.momentum, st.u, st.v, st.w, st.nu_t, buoyancy, sim.fu, sim.fv, sim.fw, k, k + 1, j0,
                     j1);
        clock.mark(Phase::Momentum);
      }
      sweeps.plane(p, k);
      clock.mark(Phase::Scalars);
    }
  }
  const std::vector<BoundaryFlux> fluxes = sweeps.fluxes();
  for (size_t s = 0; s < ns; ++s) {
    const BoundaryFlux& bf = fluxes[s];
    ScalarBudget& bud = st.budget[s];
    bud.inflow += kBudgetWeight[stage] * dt * bf.inflow;
    bud.outflow += kBudgetWeight[stage] * dt * bf.outflow;
    bud.deposited += kBudgetWeight[stage] * dt * bf.deposited;
    bud.eroded += kBudgetWeight[stage] * dt * bf.eroded;
    if (stage == 0) std::swap(st.c[s], sim.c0[s]);
  }
  clock.mark(Phase::Scalars);
}

}  // namespace

namespace {

// The rows of the scalars' dynamic SGS diffusivity (dynamic_sgs_diffusivity), one at a time:
// alpha = nu_t / Sc_sgs on row (j, k), from nu_t's row and the stratifying field's rows above
// and below (one-sided at the bed and the top), and where one rank spans a periodic x, the row's
// x ghosts (0.1 ms per step less on 480 000 cells than the x exchange after the pass).
class DynamicSgsRows {
 public:
  DynamicSgsRows(Simulation& sim, const Buoyancy& rho)
      : g_(sim.grid), nu_t_(sim.st.nu_t), rho_(*rho.field), alpha_(sim.sediment.alpha_sgs),
        n2_scale_(sim.momentum.gravity[1] * rho.ratio), n2_(sim.ext.nx), delta_(sim.ext.ny), nx_(sim.ext.nx),
        ny_(sim.ext.ny), wrap_x_(sim.decomp.px == 1 && sim.decomp.periodic_x && sim.ext.nx >= alpha_.ng) {
    for (int j = 0; j < ny_; ++j)
      delta_[j] = g_.nz == 1 ? std::sqrt(g_.dx * g_.dyf[j]) : std::cbrt(g_.dx * g_.dyf[j] * g_.dz);
  }

  void row(int j, int k) {
    const int nx = nx_, jm = std::max(j - 1, 0), jp = std::min(j + 1, ny_ - 1);
    const double* up = &rho_(0, jp, k);
    const double* dn = &rho_(0, jm, k);
    const double scale = n2_scale_ / (g_.yc[jp] - g_.yc[jm]);  // N^2 per unit difference
    const double* nt = &nu_t_(0, j, k);
    double* al = &alpha_(0, j, k);
    double* n2 = n2_.data();
    const double dj = delta_[j];
    int stratified = 0;
    for (int i = 0; i < nx; ++i) {
      n2[i] = scale * (up[i] - dn[i]);
      stratified += !sgs_schmidt_is_one(nt[i], dj, n2[i]);
    }
    if (stratified == 0) {
      std::copy_n(nt, nx, al);
    } else {
#pragma GCC ivdep
      for (int i = 0; i < nx; ++i) al[i] = nt[i] / dynamic_sgs_schmidt(nt[i], dj, n2[i]);
    }
    if (wrap_x_) wrap_row_x(al, nx, alpha_.ng);
  }

  // Whether the rows wrote their x ghosts (the ghost fill then skips the x exchange).
  bool wrapped_x() const { return wrap_x_; }

 private:
  const Grid& g_;
  const Field& nu_t_;
  const Field& rho_;
  Field& alpha_;
  const double n2_scale_;  // N^2 = g_y R d(field)/dy, g_y = gravity[1] < 0 (down): > 0 where stable
  std::vector<double> n2_, delta_;
  const int nx_, ny_;
  const bool wrap_x_;  // one rank spans a periodic x: each row writes its x ghosts too
};

// The SGS viscosity, its edge values and the scalars' SGS diffusivity, once per step from u^n
// (held over the three stages, as in most LES codes: they change on the time scale of the
// resolved eddies, not of one step, and this saves two thirds of their cost). With the dynamic
// Schmidt number the diffusivity is formed row by row inside the edge pass, which has each row
// of nu_t in cache (bench/RESULTS.md: 0.15 ms per step less on 480 000 cells); its ghost fill
// follows.
void sgs_viscosity_and_diffusivity(Simulation& sim, const Buoyancy& buoyancy, PhaseClock& clock) {
  FlowState& st = sim.st;
  const bool variable = !sim.momentum.constant_viscosity;
  compute_sgs_viscosity(sim.sgs, sim.cfg, sim.grid, sim.decomp, sim.bnd, sim.ext, st.u, st.v, st.w, st.nu_t);
  const bool dynamic_rows = forms_dynamic_alpha(sim) && buoyancy.field;
  bool wrapped = false;
  if (dynamic_rows) {
    DynamicSgsRows rows(sim, buoyancy);
    update_edge_viscosity(sim.ext, sim.cfg.nu, st.nu_t, sim.edge_viscosity, [&](int j, int k) { rows.row(j, k); });
    wrapped = rows.wrapped_x();
  } else if (variable) {
    update_edge_viscosity(sim.ext, sim.cfg.nu, st.nu_t, sim.edge_viscosity);
  }
  if (variable) sim.momentum.edges = &sim.edge_viscosity;
  clock.mark(Phase::Sgs);
  // (A constant Sc_t needs no field: the sweeps read nu_t, scalar_sgs_diffusivity().)
  if (dynamic_rows) apply_neumann_bc(sim.bnd, sim.decomp, sim.sediment.alpha_sgs, wrapped);
  else if (forms_dynamic_alpha(sim)) dynamic_sgs_diffusivity(sim, buoyancy);
  clock.mark(Phase::ScalarDiffusivity);
}

}  // namespace

// (Declared, with their descriptions, in solver/simulation.hpp.)
SgsDiffusivity scalar_sgs_diffusivity(const Simulation& sim) {
  if (forms_dynamic_alpha(sim)) return {&sim.sediment.alpha_sgs, 1.0};
  return {&sim.st.nu_t, sim.dynamic_schmidt ? 1.0 : 1.0 / sim.schmidt_sgs};
}

void dynamic_sgs_diffusivity(Simulation& sim, const Buoyancy& rho) {
  Field& alpha = sim.sediment.alpha_sgs;
  if (!rho.field) {  // no stratification: Sc_sgs = 1, the F_k -> infinity limit
    alpha.a = sim.st.nu_t.a;
    return;
  }
  DynamicSgsRows rows(sim, rho);
  for (int k = 0; k < sim.ext.nz; ++k)
    for (int j = 0; j < sim.ext.ny; ++j) rows.row(j, k);
  apply_neumann_bc(sim.bnd, sim.decomp, alpha, rows.wrapped_x());
}

void advance(Simulation& sim, double dt) {
  const Grid& g = sim.grid;
  const Decomp& d = sim.decomp;
  const Extents& e = sim.ext;
  FlowState& st = sim.st;
  const size_t ns = st.c.size();
  PhaseClock clock(sim.phase_times);  // the step's cost profile (core/phase_times.hpp)

  if (sim.bnd.has_outflow) update_outflow(g, d, sim.bnd, st.u, st.w, dt, st.outflow_velocity);
  apply_velocity_bc(sim.bnd, d, st.u, st.v, st.w, st.outflow_velocity);
  clock.mark(Phase::Boundaries);
  sim.u0.a = st.u.a;
  sim.v0.a = st.v.a;
  sim.w0.a = st.w.a;
  SedimentModel& sed = sim.sediment;
  for (int s : sed.settling) sed.deposit0[s] = st.deposit[s];
  clock.mark(Phase::StageUpdate);
  // One rank spans a periodic x: the transport sweep writes the scalars' x ghosts itself (not
  // with implicit vertical diffusion, which changes the interior after the sweep).
  const bool wrap_x = d.px == 1 && d.periodic_x && e.nx >= st.u.ng && !sim.cfg.implicit_vertical_diffusion;
  // Bed and top without inflow patches: the sweep writes the scalars' zero-gradient y ghosts too.
  const bool y_ghosts = !sim.bnd.face[2].any(FaceType::Inflow) && !sim.bnd.face[3].any(FaceType::Inflow) &&
                        e.ny >= st.u.ng && !sim.cfg.implicit_vertical_diffusion;

  for (int stage = 0; stage < 3; ++stage) {
    const double a = kStageA[stage], b = kStageB[stage];
    // Stage sums over the classes: the mixture excess density, which the momentum equation and
    // the dynamic Schmidt number read as one field, at every stage; the Richardson-Zaki factors
    // of the total solids at the first stage only, held over the step like the SGS viscosity
    // (a slowly varying coefficient of the settling speed; the power function is the costly part).
    update_stage_sums(sed, sim.momentum.excess_density_ratio, st.c, stage == 0);
    clock.mark(Phase::StageSums);
    Buoyancy buoyancy;
    if (!sed.mixture.empty()) buoyancy.field = &sed.mixture[0];
    else if (ns == 1) buoyancy = {&st.c[0], sim.momentum.excess_density_ratio[0]};
    // The SGS viscosity and the scalars' SGS diffusivity: once per step, from u^n.
    if (stage == 0) sgs_viscosity_and_diffusivity(sim, buoyancy, clock);
    if (!sed.eroding.empty()) erosion_fluxes(sim, dt, stage == 0);
    clock.mark(Phase::Erosion);
    // Momentum tendencies and the scalars' stage values (deposition and erosion at the bed);
    // plane by plane together where the scalars are swept one at a time.
    momentum_and_scalar_stage(sim, buoyancy, stage, dt, wrap_x, y_ghosts, clock);
    // The particles' reaction on the water (two-way coupling), held over the step's stages.
    if (sim.particles && sim.particles->two_way) add_particle_source(*sim.particles, e, sim.fu, sim.fv, sim.fw);
    stage_update(st.u, sim.u0, sim.fu, a, b, dt, e.u_end, e.ny, e.nz);
    stage_update(st.v, sim.v0, sim.fv, a, b, dt, e.nx, e.v_end, e.nz);
    if (!e.two_d) stage_update(st.w, sim.w0, sim.fw, a, b, dt, e.nx, e.ny, e.w_end);
    // The deposit takes the same stage combination as the concentrations: suspended + deposit
    // is conserved exactly, and D >= 0 since each Euler step erodes at most what D holds.
    for (int s : sed.settling) {
      std::vector<double>& dep = st.deposit[s];
      const std::vector<double>& d0 = sed.deposit0[s];
      const std::vector<double>& net = sed.net_deposition[s];
      for (std::size_t q = 0; q < dep.size(); ++q) dep[q] = a * d0[q] + b * (dep[q] + dt * net[q]);
    }
    clock.mark(Phase::StageUpdate);
    if (sim.cfg.implicit_vertical_diffusion) implicit_vertical_diffusion(sim, b * dt);
    clock.mark(Phase::ImplicitDiffusion);
    apply_velocity_bc_for_projection(sim.bnd, d, st.u, st.v, st.w, st.outflow_velocity);
    clock.mark(Phase::Boundaries);
    // With the volume-filtered equations the superficial velocity eps u is projected.
    const bool filtered = sim.particles && sim.particles->setup.volume_filtered;
    project(*sim.poisson, g, d, e, sim.bnd, st.u, st.v, st.w, sim.phi, filtered ? &sim.particles->fraction : nullptr);
    clock.mark(Phase::Projection);
    apply_velocity_bc(sim.bnd, d, st.u, st.v, st.w, st.outflow_velocity);
    for (size_t s = 0; s < ns; ++s) apply_scalar_bc(sim.bnd, d, st.c[s], int(s), wrap_x, y_ghosts);
    clock.mark(Phase::Boundaries);
  }
  // Kinematic pressure of the last stage: phi = (2/3) dt p.
  const double scale = 1.0 / (kStageB[2] * dt);
  for (size_t q = 0; q < st.p.a.size(); ++q) st.p.a[q] = sim.phi.a[q] * scale;
  clock.mark(Phase::Other);
  st.time += dt;
  st.step += 1;
  st.dt = dt;
}

double stable_dt(Simulation& sim) {
  PhaseClock clock(sim.phase_times);
  const Grid& g = sim.grid;
  const Extents& e = sim.ext;
  const FlowState& st = sim.st;
  double ws = 0.0, kap = sim.cfg.nu;
  for (const ScalarParams& s : sim.scalars) {
    ws = std::max(ws, s.settling_velocity);
    kap = std::max(kap, s.diffusivity);
  }
  const double sc_min = sim.dynamic_schmidt ? 1.0 : sim.schmidt_sgs;
  const bool vimp = sim.cfg.implicit_vertical_diffusion;
  double rate = 0.0;
  for (int k = 0; k < e.nz; ++k)
    for (int j = 0; j < e.ny; ++j) {
      const double idy = 1.0 / g.dyf[j];
      const double ih2 = 1.0 / (g.dx * g.dx) + (vimp ? 0.0 : idy * idy) + (e.two_d ? 0.0 : 1.0 / (g.dz * g.dz));
      for (int i = 0; i < e.nx; ++i) {
        const double uu = std::max(std::abs(st.u(i, j, k)), std::abs(st.u(i - 1, j, k)));
        const double vv = std::max(std::abs(st.v(i, j, k)), std::abs(st.v(i, j - 1, k))) + ws;
        const double ww = std::max(std::abs(st.w(i, j, k)), std::abs(st.w(i, j, k - 1)));
        const double diff = 2.0 * (std::max(kap, sim.cfg.nu) + st.nu_t(i, j, k) / std::min(sc_min, 1.0)) * ih2;
        rate = std::max(rate, uu / g.dx + vv * idy + (e.two_d ? 0.0 : ww / g.dz) + diff);
      }
    }
  rate = global_max(sim.decomp, rate);
  double dt = rate > 0 ? sim.cfg.cfl / rate : sim.cfg.dt_max;
  // A flow accelerated by buoyancy gains a dt^2 / h of CFL number within the step: keep that
  // below cfl / 2 as well, which matters when starting from rest.
  if (sim.max_acceleration > 0) dt = std::min(dt, std::sqrt(0.5 * sim.cfg.cfl * sim.min_cell_size / sim.max_acceleration));
  clock.mark(Phase::TimeStep);
  return std::min(dt, sim.cfg.dt_max);
}

}  // namespace turbid
