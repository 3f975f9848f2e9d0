#pragma once
// The typed configuration of a flow case, parsed and validated once (config.cpp) from the TOML
// document. Every key is documented in docs/case-format.md. SI units throughout.
#include <array>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "core/statistics_config.hpp"

namespace turbid {

enum class FaceType { Wall, FreeSlip, Periodic, Inflow, Outflow };
enum class Face { XLo = 0, XHi, YLo, YHi, ZLo, ZHi };
constexpr int kFaces = 6;
const char* face_name(int f);

// An axis-aligned box in physical coordinates.
struct Box {
  std::array<double, 2> x{-1e300, 1e300}, y{-1e300, 1e300}, z{-1e300, 1e300};
  bool contains(double px, double py, double pz) const {
    return px >= x[0] && px <= x[1] && py >= y[0] && py <= y[1] && pz >= z[0] && pz <= z[1];
  }
};

// A rectangle of a boundary face with its own condition (e.g. the inlet on the left wall).
struct Patch {
  FaceType type = FaceType::Wall;
  std::array<double, 2> a{-1e300, 1e300}, b{-1e300, 1e300};  // the two tangential coordinates (x<y<z order)
  double velocity = 0.0;            // inflow: normal speed into the domain [m/s]
  std::string profile = "uniform";  // inflow: "uniform" or "parabolic" (in the first tangential coordinate)
  std::vector<double> scalar_values;  // inflow: value per scalar
};

struct FaceConfig {
  FaceType type = FaceType::Wall;
  std::vector<Patch> patches;          // painted over the base type, later patches win
  std::string outflow_pressure = "neumann";  // outflow: "neumann" (convective, flux-corrected) or "dirichlet"
  std::array<double, 3> wall_velocity{0, 0, 0};  // wall: tangential velocity of a moving wall (Couette lid)
  std::string particles;  // what a Lagrangian particle meets: "wall", "open" or "" (by the type)
};

struct ScalarConfig {
  std::string name;
  double excess_density_ratio = 0.0;  // (rho_s - rho_w)/rho_w per unit of the scalar: buoyancy -g R c
  double settling_velocity = 0.0;     // clear-water [m/s], downward (along -y); derived from the law
  double diffusivity = 0.0;           // molecular [m2/s]
  // A sediment class (diameter > 0): grain properties and the laws of settling and bed exchange.
  double diameter = 0.0;              // [m]; 0: not a grain class (salt, or a constant settling speed)
  double grain_density = 2650.0;      // [kg/m3]
  std::string settling_law = "constant";  // "constant", "stokes", "schiller_naumann", "ferguson_church"
  double ferguson_church_c1 = 18.0, ferguson_church_c2 = 1.0;
  bool hindered = false;              // Richardson-Zaki hindering by the total solids fraction
  double hindered_exponent = 0.0;     // n of (1 - c)^n, derived (0 when not hindered)
  bool erosion = false;               // Garcia-Parker (1993) entrainment from the deposit
  bool solid = false;                 // counts towards the total solids fraction (diameter or settling > 0)
  double initial = 0.0;
  std::vector<std::pair<Box, double>> boxes;  // initial value inside boxes (later wins)
};

struct Config {
  // [domain]
  double lx = 1, ly = 1, lz = 1;
  double slope = 0.0;    // bed slope tan(theta), positive: bed descends along +x
  double gravity = 9.81;
  std::string vertical = "y";  // the axis gravity points down along: "y", or "x" (no scalars)
  std::array<double, 3> body_force{0, 0, 0};  // extra acceleration [m/s2], e.g. a mean pressure gradient
  // [grid]
  int nx = 16, ny = 16, nz = 1;
  std::string stretching = "uniform";
  double stretch_beta = 2.0;
  std::vector<double> y_faces;  // explicit faces (stretching = "faces")
  int px = 0, pz = 0;           // process grid (0: automatic)
  double sweep_cache_kib = 4096.0;  // cache budget of the scalar sweeps (StageSweeps)
  bool check_memory = true;  // refuse a run whose estimated memory exceeds the node's available memory
  // [fluid]
  double nu = 1e-6;
  double density = 998.2;
  bool solve_fluid = true;  // false: a particle-only case (the grid only splits the particles over ranks)
  // [time]
  double t_end = 1.0;
  double cfl = 0.4;
  double dt_max = 1e300;
  double dt_fixed = 0.0;
  bool implicit_vertical_diffusion = false;
  long max_steps = -1;
  // [les]
  std::string les_model = "smagorinsky";  // "smagorinsky", "wale", "none"
  double cs = 0.17, cw = 0.5;
  bool van_driest = true;
  double a_plus = 25.0;
  std::string schmidt_sgs_mode = "constant";  // "constant" or "dynamic" (paper eq. 6-7)
  double schmidt_sgs = 1.0;
  // [boundary]
  std::array<FaceConfig, kFaces> faces;
  // [[scalars]]
  std::vector<ScalarConfig> scalars;
  // [initial]
  std::array<double, 3> initial_velocity{0, 0, 0};
  double perturbation = 0.0;  // amplitude [m/s] of random velocity noise
  double modes = 0.0;         // amplitude [m/s] of smooth box-scale modes (a channel's transition)
  long seed = 1;
  // [diagnostics]
  std::string front_scalar;       // scalar whose front is tracked (empty: none)
  double front_threshold = 0.01;  // depth-integrated value / (H * max inflow or initial value)
  double front_origin = 0.0;      // x where the front starts (gate or inlet)
  std::vector<double> profile_stations;  // x of the vertical profiles written with each sample [m]
  std::vector<double> sample_times;      // times of the sediment samples (deposit maps, Q_s, profiles) [s]
  std::vector<double> particle_bins;     // edges of the particles' size bins (real diameter) [m]; empty: none
  double particle_bed_speed = 1e-3;      // a particle slower than this, touching a wall or another, is on the bed [m/s]
  double bed_porosity = 0.4;             // of the bed, for its thickness from the deposited mass
  // [output]
  double output_interval = 0.1;    // timeseries rows [s]
  double snapshot_interval = 0.0;  // field snapshots [s], 0: only at the end
  double checkpoint_interval = 0.0;  // [s] of simulated time, 0: only at the end
  bool plots = true;
  // [statistics]: time statistics of the flow (core/statistics_config.hpp)
  StatisticsConfig statistics;
  // [particles]: Lagrangian particles in the flow (read and validated by coupling/particles_setup)
  bool particles = false;
  // Accepted but doubtful settings, each naming its key (a settling law outside its range, sample
  // times after time.end): the run and `turbid check` print them as warnings.
  std::vector<std::string> warnings;

  bool periodic(int axis) const { return faces[2 * axis].type == FaceType::Periodic; }
  int scalar_index(const std::string& name) const;
};

// Validates doc (filling in defaults, so that doc becomes the resolved configuration) and returns
// the typed configuration. Throws ConfigError naming key, value and what is allowed.
Config parse_config(toml::table& doc);

}  // namespace turbid
