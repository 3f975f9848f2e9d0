#pragma once
// Memory a run needs, estimated from its grid and particles before anything is allocated, against
// the memory the machine has available: a grid that cannot fit (10^12 cells) is refused with the
// numbers (ConfigError, exit 2, nothing written) instead of dying in std::bad_alloc or the OOM
// killer after the run folder is made. grid.check_memory = false runs it anyway.
#include <mpi.h>

#include <string>

#include "core/config.hpp"

namespace turbid {

struct FlowParticles;

// Bytes one rank holds: the fields of its largest block (ghosts included) and its share of the
// particles that fixed-count and number-rate injectors insert. Measured on the lock exchange
// (1 and 3 scalars, 0.3 and 1.2 M cells; maximum resident size against cells with ghosts): 19.1
// and 24.6 doubles per cell, i.e. about 16.4 + 2.8 per scalar; taken as 18 + 3 per scalar (the
// fields, the RK3 work arrays, the Poisson solver's transposes), plus 30 MB of program and MPI,
// plus 500 bytes per particle (216 of storage, the rest neighbour lists and contact history).
double estimated_bytes_per_rank(const Config& c, int ranks, const FlowParticles* particles);

// The machine's available memory in bytes (MemAvailable of /proc/meminfo), or a negative value
// when it cannot be read.
double available_memory_bytes();

// Refuses (ConfigError naming grid.cells, the estimate and what is available) a run whose ranks
// on one node would need more than that node has, unless grid.check_memory = false: for `ranks`
// ranks of which ranks_on_node share this machine, or (collective over comm, every rank gets the
// same verdict) for the ranks of comm and those of them on this node.
void check_memory(const Config& c, const FlowParticles* particles, int ranks, int ranks_on_node);
void check_memory(const Config& c, const FlowParticles* particles, MPI_Comm comm);

// "12.3 GiB"
std::string format_bytes(double bytes);

}  // namespace turbid
