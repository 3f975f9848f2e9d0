#pragma once
// Checkpoint/restart. Each rank writes its whole state (fields with ghosts, budgets, deposit maps, outflow
// values, counters, run progress) in binary to RUN/checkpoint.tmp/rank_NNNN.bin, and with
// particles the DEM's state to particles_NNNN.bin (DemSystem::write_state), each file fsynced.
// The ranks agree on success (io/collective.hpp): a write failing on any rank ends the run on
// every rank (IoError with the system's reason) and leaves the previous checkpoint as it was.
// Then rank 0 marks the folder complete (RUN/checkpoint.tmp/complete) and rotates it in:
// checkpoint -> checkpoint.old, checkpoint.tmp -> checkpoint, checkpoint.old removed, each step
// fsynced before the next, so that after a crash or power loss at any point a complete
// checkpoint or checkpoint.old remains, and a restart reads it. Reading restores the state bit
// for bit on the same rank count and process grid; on another one each rank lays out its block
// from the files whose blocks overlap it (ghosts included) and the particles are re-distributed.
#include <string>
#include <utility>
#include <vector>

#include "solver/simulation.hpp"

namespace turbid {

// Bookkeeping of the run loop that a restart must continue.
struct RunProgress {
  double next_output = 0.0, next_snapshot = 0.0, next_checkpoint = 0.0;
  int snapshots_written = 0;
  int samples_done = 0;  // entries of diagnostics.sample_times written
  std::vector<double> front_t, front_x;
  std::vector<std::pair<double, std::string>> snapshot_files;
  // Each scalar's volume in the domain when the run first started (global, the same on every
  // rank): the budget's "initial". Format 04 on; empty after reading an older checkpoint.
  std::vector<double> initial_inventory;
  std::vector<std::pair<double, std::string>> particle_snapshot_files;  // particles.pvd (rank 0)
  // Written by rank 0 as text beside the binary files (not part of them): the run's resolved
  // configuration (checkpoint/case.toml), which `turbid run --restart RUN` alone continues, and
  // where it came from (checkpoint/origin.txt: case, version, revision, command line).
  std::string resolved_config, origin;
};

// The resolved configuration and origin stored with a checkpoint folder (or its .old), empty
// when the checkpoint has none (written before they were stored).
std::string checkpoint_case_file(const std::string& checkpoint_dir);
std::string checkpoint_origin(const std::string& checkpoint_dir, const std::string& key);

void write_checkpoint(const Simulation& sim, const RunProgress& prog, const std::string& run_dir);

// Loads the FFT plans saved with a checkpoint (call before the Poisson solver is built), so a
// restart repeats the original arithmetic. Returns false when the checkpoint has none.
bool import_fft_plans(const std::string& checkpoint_dir, int rank);

// Reads a checkpoint folder (RUN/checkpoint, or RUN/checkpoint.old if a rotation was interrupted).
// Throws std::runtime_error with the reason if it does not fit this run (grid, ranks, scalars).
void read_checkpoint(Simulation& sim, RunProgress& prog, const std::string& checkpoint_dir);

}  // namespace turbid
