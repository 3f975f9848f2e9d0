#pragma once
// I/O that every rank agrees on. A write that fails on one rank (a full disk there, a folder rank
// 0 cannot write) must end the run on every rank: a rank that threw while the others waited in
// the next collective call would hang them. Each rank runs its part, then all learn whether any
// failed and, if so, the message of the lowest rank that did; every rank throws it (an
// IoError, exit 1 in main, printed once by rank 0), or a ConfigError when that rank's error was
// one (bad input, exit 2).
#include <mpi.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace turbid {

// An error that every rank has: main prints it once (rank 0).
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The root's s on every rank (the others' s may hold anything).
std::string broadcast_string(const std::string& s, MPI_Comm comm, int root);

// Runs part on this rank (every rank calls this, collectively). When part threw on any rank,
// every rank throws the lowest failing rank's error: ConfigError if it was one, else IoError.
void on_every_rank(MPI_Comm comm, const std::function<void()>& part);

// Files written to survive a crash and a power loss: the data reach the disk (fsync) before the
// call returns. Failures throw std::runtime_error naming the file and the system's reason.
void write_file_durable(const std::string& path, const std::string& data);
void sync_file(const std::string& path);    // fsync of a file written by other means
// A binary checkpoint file: created, filled by write(stream), flushed, checked and fsynced.
void write_binary_durable(const std::string& path, const std::function<void(std::ostream&)>& write);
void sync_folder(const std::string& path);  // fsync of a folder: its entries (renames, new files)

// "what: the system's reason" from errno, for the messages.
std::string os_error(const std::string& what);

}  // namespace turbid
