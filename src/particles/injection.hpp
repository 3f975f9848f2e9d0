#pragma once
// Injection of particles from a region (a box) or a patch (a box with one zero extent: particle
// centres lie on the patch), either a fixed number once, or at a number rate or a mass rate
// between start and stop, in batches every `interval` seconds. Diameters come from a size
// distribution. Each injector owns its seeded generator; every rank runs the same injectors and
// so proposes the same candidates, and DemSystem::insert accepts them identically on all ranks.
//
// Parcels: with parcel = N > 1 each computational particle stands for N real ones of diameter d
// and is simulated as a coarse-grained sphere of the same density and diameter N^(1/3) d (same
// solid volume and mass; Bierwisch et al. 2009, J. Mech. Phys. Solids 57:10). Its weight N is
// stored per particle for the fluid coupling (drag and feedback of N real particles).
// Equal parcels: with parcel_diameter = D > 0 every computational particle is a sphere of
// diameter D standing for N = (D / d)^3 real particles of the drawn diameter d (so N differs from
// parcel to parcel and every parcel has the same mass). The DEM then steps with one contact time
// for all sizes, and the transfer kernel sees one particle size. For the real particles to follow
// the size distribution by number (and so the mass per size to follow it too), the parcels' d are
// drawn from the mass-weighted distribution d^3 f(d) (by rejection with (d / d_max)^3).
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "particles/size_distribution.hpp"
#include "particles/vec3.hpp"

namespace turbid {

struct InjectorSpec {
  std::string name = "injector";
  Vec3 lo, hi;              // region; a patch has lo[k] == hi[k] in one direction
  Vec3 velocity;
  SizeDistribution size = FixedSize{};
  int material = 0;
  double density = 2650;    // of the material (filled by the config)
  double parcel = 1;        // real particles per computational particle
  double parcel_diameter = 0;  // > 0: equal parcels of this diameter (N = (D / d)^3 each)
  // A patch on a domain face (an inflow): each particle's centre one radius inside it, along the
  // velocity, so that it does not start overlapping the face.
  bool inset = false;
  long count = 0;           // > 0: insert this many once at `start`
  double number_rate = 0;   // particles per second (computational particles)
  double mass_rate = 0;     // kg/s (real mass)
  double start = 0, stop = std::numeric_limits<double>::infinity();
  double interval = 1e-3;   // seconds between batches for rate injection
  int max_attempts = 200;   // placement tries per particle
  uint64_t seed = 1;
};

// What an injector has done so far (checkpoints).
struct InjectorState {
  std::array<uint64_t, 4> rng{};
  bool done_once = false;
  double next_batch = 0, owed_number = 0, owed_mass = 0;
};

struct Candidate {
  double radius;            // simulated radius (parcel-scaled)
  Vec3 vel;
  float weight = 1.0f;      // real particles it stands for
};

class Injector {
 public:
  explicit Injector(InjectorSpec s);
  // The particles due in (t_prev, t]; empty when none. Diameters drawn here, positions later.
  std::vector<Candidate> due(double t_prev, double t);
  Rng& rng() { return rng_; }
  const InjectorSpec& spec() const { return spec_; }
  Vec3 random_position(double radius);
  double simulated_radius(double d) const;
  // The real particles a parcel of real diameter d stands for.
  double weight(double d) const;
  // The largest simulated diameter the injector makes.
  double max_simulated_diameter() const;
  bool must_fit_all() const { return spec_.count > 0; }
  InjectorState state() const { return {rng_.state(), done_once_, next_batch_, owed_number_, owed_mass_}; }
  void set_state(const InjectorState& s) {
    rng_.set_state(s.rng);
    done_once_ = s.done_once;
    next_batch_ = s.next_batch;
    owed_number_ = s.owed_number;
    owed_mass_ = s.owed_mass;
  }

 private:
  InjectorSpec spec_;
  Rng rng_;
  bool done_once_ = false;
  double next_batch_ = 0;
  double owed_number_ = 0, owed_mass_ = 0;
};

}  // namespace turbid
