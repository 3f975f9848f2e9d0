#pragma once
// Helpers for flow tests: build a Simulation from TOML text, set fields from functions, run.
#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "solver/simulation.hpp"
#include "core/config_reader.hpp"
#include "coupling/particles_setup.hpp"
#include "flow/projection.hpp"

namespace turbid::testing {

// The [boundary] lines of a box periodic in x and z.
inline const std::string kPeriodicXZ = R"(x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
)";

// A [boundary] table: free-slip floor and lid, periodic in x and z.
inline const std::string kFreeSlipYPeriodicXZ = "[boundary]\ny_lo = { type = \"free_slip\" }\ny_hi = { type = \"free_slip\" }\n" + kPeriodicXZ;

// Water at 20 C with the nominal kinematic viscosity, no LES model, an end time of 1 s: the
// [fluid], [time] and [les] tables of a small laminar test case.
inline const std::string kLaminarWater = R"([fluid]
viscosity = 1.0e-6
density = 998.2
[time]
end = 1.0
[les]
model = "none"
)";

// A material of quartz's density and an injector that is never due (start = 100 s), for tests
// that place their particles by hand (DemSystem::add_particle); the injector's diameter sizes
// the contact search and the time step.
inline std::string hand_placed_quartz(const std::string& diameter, const std::string& youngs_modulus) {
  return R"(
[[particles.materials]]
density = 2650.0
youngs_modulus = )" + youngs_modulus + R"(
[[particles.injection]]  # never due
start = 100.0
count = 1
diameter = )" + diameter + "\n";
}

inline std::unique_ptr<Simulation> make_sim(const std::string& toml_text, MPI_Comm comm = MPI_COMM_WORLD) {
  toml::table doc = toml::parse(toml_text);
  Config c = parse_config(doc);
  Log log;
  log.quiet = true;
  return make_simulation(c, comm, log);
}

// A Simulation with the case's [particles] built on its partition and coupled to its fluid (the
// DEM not initialised yet: add particles, then initialize()).
inline std::unique_ptr<Simulation> make_coupled_sim(const std::string& toml_text, MPI_Comm comm = MPI_COMM_WORLD) {
  toml::table doc = toml::parse(toml_text);
  const Config c = parse_config(doc);
  const FlowParticles fp = read_flow_particles(doc, c);
  Log log;
  log.quiet = true;
  auto sim = make_simulation(c, comm, log);
  sim->particles = make_flow_particles(fp, sim->decomp, sim->grid);
  couple_to_fluid(*sim->particles, sim->grid, sim->decomp, sim->st, c.density, c.nu * c.density);
  return sim;
}

// One fluid step of a coupled Simulation as the run loop takes it: the particles over the step
// (feeling the fluid at its start), their reaction, then the fluid.
inline void coupled_step(Simulation& sim, double dt) {
  start_particle_source(*sim.particles, sim.grid, sim.decomp, sim.st.p);
  sim.particles->dem->advance(dt);
  finish_particle_source(*sim.particles, sim.grid, sim.decomp, sim.cfg.density, dt);
  advance(sim, dt);
}

// A small periodic x-z channel (the channel benchmark's set-up: body force, stretched y,
// Smagorinsky with the dynamic Sc_sgs) with two settling classes, the second one hindered, each
// in a box near the bed. [grid] and [time] take extra lines (process grid, implicit diffusion).
inline std::string periodic_two_class_case(const std::string& grid_extra = "", const std::string& time_extra = "") {
  return R"(
[domain]
length = [0.2, 0.1, 0.1]
body_force = [0.002, 0.0, 0.0]
[grid]
cells = [16, 12, 8]
stretching = "tanh_both"
beta = 1.5
)" + grid_extra + R"(
[time]
end = 1.0
)" + time_extra + R"(
[les]
model = "smagorinsky"
schmidt_sgs_model = "dynamic"
[[scalars]]
name = "a"
diameter = 30.0e-6
[[scalars.box]]
x = [0.1, 0.2]
y = [0.0, 0.05]
z = [0.0, 0.1]
value = 0.002
[[scalars]]
name = "b"
diameter = 60.0e-6
hindered = true
[[scalars.box]]
x = [0.1, 0.2]
y = [0.0, 0.05]
z = [0.0, 0.1]
value = 0.003
[boundary]
x_lo = { type = "periodic" }
x_hi = { type = "periodic" }
z_lo = { type = "periodic" }
z_hi = { type = "periodic" }
[initial]
velocity = [0.05, 0.0, 0.0]
perturbation = 0.01
)";
}

using Fn3 = std::function<double(double, double, double)>;

// Sets u, v, w on their faces from functions of (x, y, z) and refreshes the ghosts.
inline void set_velocity(Simulation& sim, const Fn3& fu, const Fn3& fv, const Fn3& fw) {
  const Grid& g = sim.grid;
  const Decomp& d = sim.decomp;
  for (int k = 0; k < d.nzl; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < d.nxl; ++i) {
        const double xc = g.x_centre(d.i0 + i), xf = (d.i0 + i + 1) * g.dx;
        const double zc = g.z_centre(d.k0 + k), zf = (d.k0 + k + 1) * g.dz;
        sim.st.u(i, j, k) = fu(xf, g.yc[j], zc);
        sim.st.v(i, j, k) = j < g.ny - 1 ? fv(xc, g.yf[j + 1], zc) : 0.0;
        sim.st.w(i, j, k) = g.nz > 1 ? fw(xc, g.yc[j], zf) : 0.0;
      }
  apply_velocity_bc(sim.bnd, d, sim.st.u, sim.st.v, sim.st.w, sim.st.outflow_velocity);
}

// Sets u, v, w on every node, ghosts included, from functions of (x, y, z), with no boundary
// condition applied: beyond the walls the ghost nodes continue the grid (the centres mirrored,
// the faces at the ghost cells' heights), so a linear field stays linear there.
inline void set_velocity_all_nodes(Simulation& sim, const Fn3& fu, const Fn3& fv, const Fn3& fw) {
  const Grid& g = sim.grid;
  const Decomp& d = sim.decomp;
  for (int k = -g.ng; k < d.nzl + g.ng; ++k)
    for (int j = -g.ng; j < g.ny + g.ng; ++j)
      for (int i = -g.ng; i < d.nxl + g.ng; ++i) {
        const double xc = (d.i0 + i + 0.5) * g.dx, xf = (d.i0 + i + 1) * g.dx;
        const double zc = (d.k0 + k + 0.5) * g.dz, zf = (d.k0 + k + 1) * g.dz;
        const double yc = g.yc[j];
        // v(j) sits at yf[j + 1]; beyond the faces array continue with the ghost cells' heights
        const double yf = j + 1 <= g.ny ? (j + 1 >= 0 ? g.yf[size_t(j + 1)] : -g.yf[size_t(-(j + 1))])
                                        : 2 * g.ly - g.yf[size_t(2 * g.ny - (j + 1))];
        sim.st.u(i, j, k) = fu(xf, yc, zc);
        sim.st.v(i, j, k) = fv(xc, yf, zc);
        sim.st.w(i, j, k) = fw(xc, yc, zf);
      }
}

inline void set_scalar(Simulation& sim, int s, const Fn3& f) {
  const Grid& g = sim.grid;
  const Decomp& d = sim.decomp;
  for (int k = 0; k < d.nzl; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < d.nxl; ++i) sim.st.c[s](i, j, k) = f(g.x_centre(d.i0 + i), g.yc[j], g.z_centre(d.k0 + k));
  apply_scalar_bc(sim.bnd, d, sim.st.c[s], s);
}

// Advances to t_end with the given fixed step (the last step shortened to land on t_end).
inline void run_to(Simulation& sim, double t_end, double dt) {
  while (sim.st.time < t_end - 1e-12 * t_end) advance(sim, std::min(dt, t_end - sim.st.time));
}

inline double observed_order(double e_coarse, double e_fine, double ratio = 2.0) {
  return std::log(e_coarse / e_fine) / std::log(ratio);
}

}  // namespace turbid::testing
