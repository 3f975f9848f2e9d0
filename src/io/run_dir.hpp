#pragma once
// The run folder: created once by rank 0, never overwritten silently.
#include <string>
#include <vector>

namespace turbid {

struct RunOptions {
  std::string case_path;
  std::string output_dir;     // empty: runs/<case name>, suffixed -2, -3, ... when taken
  std::vector<std::string> overrides;  // "key=value" from --set
  std::string restart;        // checkpoint folder to continue from (empty: fresh start)
  bool overwrite = false;     // allow an existing output folder
  bool quiet = false;
  std::vector<std::string> command_line;  // argv, for run.log and summary.json
  bool allow_changes = false;  // a restart may change keys of the physics and the grid
  std::string original_case;   // the case file of the run a restart continues (its name, messages)
};

// Name of the case: the folder holding case.toml, or the file stem.
std::string case_name(const std::string& case_path);

// Picks and creates the output folder (rank 0 only). Throws ConfigError when an explicitly
// named folder exists and is not empty and overwrite is false.
std::string prepare_run_dir(const RunOptions& opt);

// The claim of one run on its folder: DIR/.turbid.lock, created exclusively, holding the process
// id and host of the run. A second run into the same folder while the first is alive is refused
// (ConfigError naming the first); a lock left by a run that died is taken over. Released (the
// file removed) by release() or the destructor; rank 0 only.
class RunLock {
 public:
  RunLock() = default;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock() { release(); }
  void claim(const std::string& dir);
  void release();

 private:
  std::string path_;
};

// Writes text to path atomically (temporary file + rename), on disk when it returns (fsync of the
// file and its folder); throws std::runtime_error with the system's reason.
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace turbid
