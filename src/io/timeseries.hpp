#pragma once
// timeseries.csv: one row per diagnostic interval; written by rank 0 and flushed every row so a
// crashed run keeps its history. On restart the file is appended to.
#include <cstdio>
#include <string>
#include <vector>

namespace turbid {

class TimeSeries {
 public:
  TimeSeries() = default;
  // Opens path (rank 0 only; other ranks keep a closed writer). append=true continues a file.
  TimeSeries(const std::string& path, std::vector<std::string> columns, bool is_root, bool append = false);
  ~TimeSeries();
  TimeSeries(const TimeSeries&) = delete;
  TimeSeries& operator=(const TimeSeries&) = delete;
  TimeSeries(TimeSeries&& o) noexcept;
  TimeSeries& operator=(TimeSeries&& o) noexcept;
  void row(const std::vector<double>& values);

 private:
  std::FILE* f_ = nullptr;
  size_t ncol_ = 0;
  std::string path_;  // for the messages
};

// A number as JSON text with `precision` significant digits; NaN and infinities (a run that blew
// up) become null, since JSON has no literal for them.
std::string json_number(double v, int precision = 12);
// A string as a JSON string literal (quotes, backslashes and control characters escaped).
std::string json_string(const std::string& s);

// Minimal JSON object writer for summary.json: keys in insertion order, numbers and strings.
class JsonObject {
 public:
  void add(const std::string& key, double v);
  void add(const std::string& key, const std::string& v);
  void add_raw(const std::string& key, const std::string& json);
  std::string str() const;

 private:
  std::vector<std::pair<std::string, std::string>> items_;
};

}  // namespace turbid
