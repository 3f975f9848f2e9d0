#include "io/run_dir.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/config_reader.hpp"
#include "io/collective.hpp"

namespace fs = std::filesystem;

namespace turbid {

std::string case_name(const std::string& case_path) {
  fs::path p(case_path);
  if (p.filename() == "case.toml" && p.has_parent_path()) return fs::absolute(p).parent_path().filename().string();
  return p.stem().string();
}

std::string prepare_run_dir(const RunOptions& opt) {
  std::string dir = opt.output_dir;
  if (dir.empty()) {
    const std::string base = "runs/" + case_name(opt.case_path);
    dir = base;
    for (int n = 2; fs::exists(dir); ++n) dir = base + "-" + std::to_string(n);
  } else if (fs::exists(dir) && !fs::is_empty(dir) && !opt.overwrite) {
    throw ConfigError("output folder '" + dir + "' exists and is not empty; choose another --output or pass --overwrite");
  }
  fs::create_directories(dir);
  return dir;
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  write_file_durable(tmp, text);
  fs::rename(tmp, path);
  const fs::path folder = fs::path(path).parent_path();
  sync_folder(folder.empty() ? "." : folder.string());
}

namespace {
std::string host_name() {
  char h[256] = {};
  if (gethostname(h, sizeof h - 1) != 0) return "unknown";
  return h;
}
}  // namespace

void RunLock::claim(const std::string& dir) {
  const std::string path = dir + "/.turbid.lock";
  const std::string me = std::to_string(static_cast<long>(getpid())) + " " + host_name() + "\n";
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      const bool ok = ::write(fd, me.data(), me.size()) == static_cast<ssize_t>(me.size());
      ::close(fd);
      if (!ok) throw std::runtime_error("cannot write " + path);
      path_ = path;
      return;
    }
    if (errno != EEXIST) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
    // Held: by a live run (refused), or left by one that died (taken over once).
    long pid = 0;
    std::string host;
    std::ifstream(path) >> pid >> host;
    const bool alive = host == host_name() && pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
    if (alive || (host != host_name() && !host.empty()))
      throw ConfigError("output folder '" + dir + "' is in use by another run (process " + std::to_string(pid) + " on " +
                        (host.empty() ? "?" : host) + ", " + path + "); wait for it, or choose another --output" +
                        (alive ? "" : " (remove the file if that run is gone)"));
    std::error_code ec;
    fs::remove(path, ec);
  }
  throw std::runtime_error("cannot claim " + path);
}

void RunLock::release() {
  if (path_.empty()) return;
  std::error_code ec;
  fs::remove(path_, ec);
  path_.clear();
}

}  // namespace turbid
