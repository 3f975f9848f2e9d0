#pragma once
#include <mpi.h>

#include <toml++/toml.h>

#include <string>

#include "core/config.hpp"
#include "coupling/particles_setup.hpp"
#include "io/run_dir.hpp"

namespace turbid {

// Runs a case, with or without particles, with or without the fluid (the document has been
// parsed and overridden; parse_config validates it).
// Returns the process exit status: 0 done, 4 blow-up, 128+signal when interrupted; bad input
// (the case, the process grid, a checkpoint that does not fit) throws ConfigError before anything
// is written. `program` is argv[0], for the restart command printed on interrupt.
int run_case(toml::table& doc, const RunOptions& opt, MPI_Comm comm, const std::string& program = "turbid");

// Throws ConfigError naming grid.ranks (or grid.cells) when the process grid that `size` ranks
// get for this case cannot work: a grid.ranks that does not match, blocks too small for the
// grid or for the particles' halo.
void check_process_grid(const Config& c, int size, const FlowParticles* particles);

}  // namespace turbid
