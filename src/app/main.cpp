// turbid command line:
//   turbid run CASE.toml [--set key=value ...] [--output DIR] [--overwrite] [--restart RUN [--allow-changes]]
//   turbid run --restart RUN [--set key=value ...]   continue a run with its own stored configuration
//   turbid check CASE.toml [--set key=value ...]     validate and print the resolved configuration
//   turbid --version
// Exit status: 0 success, 1 runtime failure, 2 bad input, 4 blow-up, 128+N interrupted by signal N.
#include <mpi.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/memory_check.hpp"
#include "app/run_case.hpp"
#include "core/config.hpp"
#include "coupling/particles_setup.hpp"
#include "core/config_reader.hpp"
#include "core/fp_mode.hpp"
#include "io/checkpoint.hpp"
#include "io/collective.hpp"
#include "io/run_dir.hpp"

namespace {

toml::table load(const turbid::RunOptions& opt) {
  namespace fs = std::filesystem;
  // A folder reads as an empty document, which would be reported as a missing key.
  if (fs::is_directory(opt.case_path)) {
    const fs::path inside = fs::path(opt.case_path) / "case.toml";
    throw turbid::ConfigError("is a directory, not a case file" +
                              (fs::exists(inside) ? " (did you mean " + inside.string() + "?)" : std::string()));
  }
  toml::table doc = turbid::parse_case_file(opt.case_path);
  for (const std::string& s : opt.overrides) turbid::apply_override(doc, s);
  return doc;
}

// --restart RUN (a run folder) stands for RUN/checkpoint; without a case file the case is the
// checkpoint's own resolved configuration (checkpoint/case.toml).
turbid::RunOptions resolve_restart(turbid::RunOptions opt) {
  namespace fs = std::filesystem;
  if (opt.restart.empty()) {
    if (opt.case_path.empty())
      throw turbid::ConfigError("run: give a case file (cases/NAME/case.toml), or --restart RUN to continue a run");
    return opt;
  }
  fs::path r = fs::path(opt.restart).lexically_normal();
  if (!r.has_filename()) r = r.parent_path();  // RUN/ (a shell completes it so)
  if (fs::is_directory(r / "checkpoint") || fs::is_directory(r / "checkpoint.old")) opt.restart = (r / "checkpoint").string();
  if (opt.case_path.empty()) {
    if (!fs::is_directory(opt.restart) && !fs::is_directory(opt.restart + ".old"))
      throw turbid::ConfigError("--restart " + opt.restart + ": no such run or checkpoint folder");
    const std::string stored = turbid::checkpoint_case_file(opt.restart);
    if (stored.empty())
      throw turbid::ConfigError("--restart " + opt.restart +
                                ": the checkpoint holds no case.toml (written by an older turbid): give the case file "
                                "and the run's --set overrides");
    opt.case_path = stored;
    opt.original_case = turbid::checkpoint_origin(opt.restart, "case");
  }
  return opt;
}

// Particles are a [particles] section of a case; a [dem] table is named so in the error.
void refuse_dem_table(const toml::table& doc) {
  if (doc.contains("dem"))
    throw turbid::ConfigError("unknown key 'dem': particles go in a [particles] section of the case, and a case of "
                              "particles alone sets fluid.solve = false (docs/case-format.md)");
}

int check(const turbid::RunOptions& opt, int rank) {
  toml::table doc = load(opt);
  refuse_dem_table(doc);
  const turbid::Config c = turbid::parse_config(doc);
  std::optional<turbid::FlowParticles> particles;
  if (c.particles) particles = turbid::read_flow_particles(doc, c);
  // A given process grid fixes the rank count: check it for that many ranks.
  const int ranks = c.px * c.pz;
  if (ranks > 0) turbid::check_process_grid(c, ranks, particles ? &*particles : nullptr);
  // The memory of the run on this machine, all its ranks here (one unless grid.ranks says).
  const int run_ranks = std::max(ranks, 1);
  turbid::check_memory(c, particles ? &*particles : nullptr, run_ranks, run_ranks);
  if (rank == 0) {
    for (const std::string& w : c.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    std::cout << "# " << opt.case_path << ": valid\n";
    std::cout << "# memory: about "
              << turbid::format_bytes(turbid::estimated_bytes_per_rank(c, run_ranks, particles ? &*particles : nullptr))
              << " per rank on " << run_ranks << " rank(s)\n";
    if (ranks > 0)
      std::cout << "# grid.ranks = [" << c.px << ", " << c.pz << "]: run it on " << ranks << " rank(s) (mpiexec -n "
                << ranks << ")\n";
    std::cout << turbid::to_toml_string(doc);
  }
  return 0;
}

int run(const turbid::RunOptions& given, MPI_Comm comm, const std::string& program) {
  const turbid::RunOptions opt = resolve_restart(given);
  toml::table doc = load(opt);
  refuse_dem_table(doc);
  return turbid::run_case(doc, opt, comm, program);
}

// The --set that a key error is about, or "" when it is the case file's: an unknown key is then
// not looked for in the file. The readers name a key "key 'a.b[0].c'" or "unknown key '...'";
// an override's path is a.b.0.c (or a table above or below the key: --set foo.bar=1 makes an
// unknown key 'foo').
std::string override_of(const std::string& message, const std::vector<std::string>& overrides) {
  std::string key;
  for (const char* lead : {"key '", "unknown key '"}) {
    const std::size_t b = std::strlen(lead), e = message.find('\'', b);
    if (message.rfind(lead, 0) == 0 && e != std::string::npos) key = message.substr(b, e - b);
  }
  if (key.empty()) return "";
  std::string k;
  for (char ch : key)
    if (ch != ']') k += ch == '[' ? '.' : ch;
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {  // the last --set of a key wins
    const std::string path = it->substr(0, it->find('='));
    if (path == k || path.rfind(k + ".", 0) == 0 || k.rfind(path + ".", 0) == 0) return *it;
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  turbid::flush_subnormals_to_zero();  // subnormal doubles as 0 (core/fp_mode.hpp)
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);

  CLI::App app{"turbid: LES of particle-laden density (turbidity) currents"};
  app.set_version_flag("--version", std::string("turbid ") + TURBID_VERSION);
  app.require_subcommand(1);
  turbid::RunOptions opt;
  opt.command_line.assign(argv, argv + argc);
  auto* run_cmd = app.add_subcommand("run", "run a case");
  run_cmd->add_option("case", opt.case_path, "case file (cases/NAME/case.toml); optional with --restart");
  run_cmd->add_option("--set", opt.overrides, "override a key, e.g. --set time.end=5 --set grid.cells=[64,32,1]");
  run_cmd->add_option("-o,--output", opt.output_dir, "output folder (default runs/CASE, or runs/CASE-N if taken)");
  run_cmd->add_flag("--overwrite", opt.overwrite, "allow writing into an existing, non-empty output folder");
  run_cmd->add_option("--restart", opt.restart, "continue a run (its folder RUN, or RUN/checkpoint)");
  run_cmd->add_flag("--allow-changes", opt.allow_changes,
                    "let a restart change keys of the physics or the grid (with --set or another case file)");
  run_cmd->add_flag("-q,--quiet", opt.quiet, "no progress output");
  auto* check_cmd = app.add_subcommand("check", "validate a case and print the resolved configuration");
  check_cmd->add_option("case", opt.case_path, "case file")->required();
  check_cmd->add_option("--set", opt.overrides, "override a key");

  int status = 0;
  try {
    app.parse(argc, argv);
    status = run_cmd->parsed() ? run(opt, MPI_COMM_WORLD, argv[0]) : check(opt, rank);
  } catch (const CLI::ParseError& e) {
    status = rank == 0 ? app.exit(e) : (e.get_exit_code() == 0 ? 0 : 2);
    if (status != 0) status = 2;
  } catch (const turbid::ConfigError& e) {
    const std::string from = override_of(e.what(), opt.overrides);
    const std::string where = !from.empty()            ? "--set " + from
                              : !opt.case_path.empty() ? opt.case_path
                                                       : "--restart " + opt.restart;
    if (rank == 0) std::fprintf(stderr, "error: %s: %s\n", where.c_str(), e.what());
    status = 2;
  } catch (const turbid::IoError& e) {  // every rank has it: said once
    if (rank == 0) std::fprintf(stderr, "error: %s\n", e.what());
    status = 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error (rank %d): %s\n", rank, e.what());
    status = 1;
  }
  MPI_Finalize();
  return status;
}
