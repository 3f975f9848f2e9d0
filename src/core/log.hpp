#pragma once
// Terminal output: only rank 0 prints progress; errors from any rank go to stderr. With a file
// (the run folder's run.log, open on rank 0) every line also goes there, under -q too.
#include <cstdio>
#include <memory>
#include <string>

namespace turbid {

struct Log {
  int rank = 0;
  bool quiet = false;
  std::shared_ptr<std::FILE> file;  // run.log (rank 0), or null
  template <class... A>
  void info(const char* fmt, A... a) const {
    if (rank != 0) return;
    if (!quiet) {
      std::printf(fmt, a...);
      std::fflush(stdout);
    }
    to_file("", fmt, a...);
  }
  template <class... A>
  void warn(const char* fmt, A... a) const {
    if (rank != 0) return;
    std::fprintf(stderr, "warning: ");
    std::fprintf(stderr, fmt, a...);
    std::fflush(stderr);
    to_file("warning: ", fmt, a...);
  }
  // Opens path for the log (rank 0); returns false when it cannot be written.
  bool open_file(const std::string& path, bool append) {
    if (rank != 0) return true;
    std::FILE* f = std::fopen(path.c_str(), append ? "a" : "w");
    if (!f) return false;
    file.reset(f, [](std::FILE* g) { std::fclose(g); });
    return true;
  }

 private:
  template <class... A>
  void to_file(const char* lead, const char* fmt, A... a) const {
    if (!file) return;
    std::fputs(lead, file.get());
    std::fprintf(file.get(), fmt, a...);
    std::fflush(file.get());
  }
};

}  // namespace turbid
