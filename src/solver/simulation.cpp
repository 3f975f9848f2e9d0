#include "solver/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "diagnostics/statistics.hpp"
#include "flow/outflow.hpp"
#include "flow/projection.hpp"

namespace turbid {

Simulation::~Simulation() {
  particles.reset();  // frees its communicator, a duplicate of the decomposition's
  poisson.reset();
  free_decomp(decomp);
}

Grid make_grid(const Config& c) {
  std::vector<double> faces =
      c.stretching == "faces" ? c.y_faces : stretched_faces(c.stretching, c.ny, c.ly, c.stretch_beta);
  return Grid::make(c.nx, c.ny, c.nz, c.lx, c.ly, c.lz, faces);
}

std::vector<double> scalar_reference(const Config& c) {
  std::vector<double> ref(c.scalars.size(), 0.0);
  for (size_t s = 0; s < c.scalars.size(); ++s) {
    ref[s] = c.scalars[s].initial;
    for (const auto& [box, v] : c.scalars[s].boxes) ref[s] = std::max(ref[s], v);
    for (const FaceConfig& f : c.faces)
      for (const Patch& p : f.patches)
        if (p.type == FaceType::Inflow) ref[s] = std::max(ref[s], p.scalar_values[s]);
  }
  return ref;
}

namespace {

void initial_condition(Simulation& sim) {
  const Config& c = sim.cfg;
  const Grid& g = sim.grid;
  const Decomp& d = sim.decomp;
  FlowState& st = sim.st;
  // Velocity: uniform value plus seeded noise. The noise of each face depends on its global
  // index only, so the initial field is the same on any number of ranks.
  const bool noise = c.perturbation > 0.0;
  // splitmix64 of (seed, component, global face index): cheap, and independent of the ranks.
  auto hash_noise = [&](int comp, int gi, int j, int gk) {
    std::uint64_t z = std::uint64_t(c.seed) * 0x9E3779B97F4A7C15ull ^
                      ((std::uint64_t(comp) << 60) | (std::uint64_t(gk) << 40) | (std::uint64_t(j) << 20) |
                       std::uint64_t(gi));
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    const double unit = double(z >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
    return c.perturbation * (2.0 * unit - 1.0);
  };
  // Smooth modes of the box's size, vanishing at y = 0 and Ly, at the component's own face: a
  // perturbation that a periodic channel's turbulence grows from, where grid-scale noise decays
  // (the projection below makes the sum divergence-free).
  auto box_modes = [&](int comp, int i, int j, int k) {
    const double pi = 3.14159265358979323846;
    const double x = comp == 0 ? (d.i0 + i + 1) * g.dx : g.x_centre(d.i0 + i);
    const double y = comp == 1 ? g.yf[std::size_t(j + 1)] : g.yc[j];
    const double z = comp == 2 ? (d.k0 + k + 1) * g.dz : g.z_centre(d.k0 + k);
    const double ax = 2 * pi * x / g.lx, az = 2 * pi * z / g.lz, wall = std::sin(pi * y / g.ly);
    if (comp == 0) return c.modes * wall * (std::sin(2 * az) * std::cos(ax) + std::sin(3 * az + 2 * ax));
    if (comp == 1) return c.modes * wall * wall * std::sin(ax) * std::cos(2 * az);
    return g.nz == 1 ? 0.0 : c.modes * wall * std::cos(3 * ax) * std::sin(az);
  };
  Field* comp[3] = {&st.u, &st.v, &st.w};
  for (int q = 0; q < 3; ++q)
    for (int k = 0; k < d.nzl; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < d.nxl; ++i) {
          double val = c.initial_velocity[q];
          if (noise && !(q == 2 && g.nz == 1)) val += hash_noise(q, d.i0 + i, j, d.k0 + k);
          if (c.modes > 0.0) val += box_modes(q, i, j, k);
          (*comp[q])(i, j, k) = val;
        }
  for (size_t s = 0; s < c.scalars.size(); ++s)
    for (int k = 0; k < d.nzl; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < d.nxl; ++i) {
          const double x = g.x_centre(d.i0 + i), y = g.yc[j], z = g.z_centre(d.k0 + k);
          double val = c.scalars[s].initial;
          for (const auto& [box, v] : c.scalars[s].boxes)
            if (box.contains(x, y, z)) val = v;
          st.c[s](i, j, k) = val;
        }
  st.outflow_velocity = make_outflow_velocity(sim.bnd, d);
  apply_velocity_bc(sim.bnd, d, st.u, st.v, st.w, st.outflow_velocity, true);
  project(*sim.poisson, g, d, sim.ext, sim.bnd, st.u, st.v, st.w, sim.phi);
  apply_velocity_bc(sim.bnd, d, st.u, st.v, st.w, st.outflow_velocity);
  for (size_t s = 0; s < c.scalars.size(); ++s) apply_scalar_bc(sim.bnd, d, st.c[s], int(s));
  st.p.fill(0.0);
}

}  // namespace

std::unique_ptr<Simulation> make_simulation(const Config& c, MPI_Comm comm, Log log) {
  auto sim = std::make_unique<Simulation>();
  sim->cfg = c;
  sim->log = log;
  sim->grid = make_grid(c);
  sim->decomp = make_decomp(comm, sim->grid, c.periodic(0), c.periodic(2), c.px, c.pz);
  sim->log.rank = sim->decomp.rank;
  const Grid& g = sim->grid;
  const Decomp& d = sim->decomp;
  sim->ext = make_extents(c, g, d);
  sim->bnd = make_boundaries(c, g, d);
  sim->sgs = make_sgs_model(c);
  sim->momentum.nu = c.nu;
  sim->momentum.gravity = gravity_vector(c);
  sim->momentum.body_force = c.body_force;
  sim->momentum.implicit_vertical_diffusion = c.implicit_vertical_diffusion;
  sim->momentum.constant_viscosity = c.les_model == "none";
  for (const ScalarConfig& s : c.scalars) {
    sim->momentum.excess_density_ratio.push_back(s.excess_density_ratio);
    sim->scalars.push_back(
        ScalarParams{s.diffusivity, s.settling_velocity, s.hindered_exponent, c.implicit_vertical_diffusion});
  }
  {
    const auto ref = scalar_reference(c);
    double a = std::hypot(c.body_force[0], c.body_force[1], c.body_force[2]);
    for (size_t s = 0; s < c.scalars.size(); ++s) a += c.gravity * std::abs(c.scalars[s].excess_density_ratio) * ref[s];
    sim->max_acceleration = a;
    double h = std::min(g.dx, g.nz > 1 ? g.dz : g.dx);
    for (int j = 0; j < g.ny; ++j) h = std::min(h, g.dyf[j]);
    sim->min_cell_size = h;
  }
  sim->poisson = std::make_unique<PoissonSolver>(g, d, poisson_boundaries(c));
  const int nx = d.nxl, ny = g.ny, nz = d.nzl, ng = g.ng;
  FlowState& st = sim->st;
  for (Field* f : {&st.u, &st.v, &st.w, &st.p, &st.nu_t, &sim->u0, &sim->v0, &sim->w0, &sim->fu, &sim->fv, &sim->fw,
                   &sim->phi})
    *f = Field(nx, ny, nz, ng);
  sim->dynamic_schmidt = c.schmidt_sgs_mode == "dynamic";
  sim->schmidt_sgs = c.schmidt_sgs;
  st.c.assign(c.scalars.size(), Field(nx, ny, nz, ng));
  sim->c0 = st.c;
  st.budget.assign(c.scalars.size(), ScalarBudget{});
  sim->sediment = make_sediment_model(c, st.u, nx, nz, st.deposit);
  initial_condition(*sim);
  sim->max_initial_scalar_divergence = max_divergence(*sim);
  return sim;
}

double max_divergence(Simulation& sim) {
  Field& div = sim.phi;
  divergence(sim.grid, sim.ext, sim.st.u, sim.st.v, sim.st.w, div);
  double m = 0.0, umax = 0.0;
  for (int k = 0; k < sim.ext.nz; ++k)
    for (int j = 0; j < sim.ext.ny; ++j)
      for (int i = 0; i < sim.ext.nx; ++i) {
        const double h = std::min(sim.grid.dx, sim.grid.dyf[j]);
        m = std::max(m, std::abs(div(i, j, k)) * h);
        umax = std::max({umax, std::abs(sim.st.u(i, j, k)), std::abs(sim.st.v(i, j, k)), std::abs(sim.st.w(i, j, k))});
      }
  m = global_max(sim.decomp, m);
  umax = global_max(sim.decomp, umax);
  return umax > 0 ? m / umax : m;
}

}  // namespace turbid
