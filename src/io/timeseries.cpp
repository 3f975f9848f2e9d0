#include "io/timeseries.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "io/collective.hpp"

namespace turbid {

TimeSeries::TimeSeries(const std::string& path, std::vector<std::string> columns, bool is_root, bool append)
    : ncol_(columns.size()) {
  if (!is_root) return;
  f_ = std::fopen(path.c_str(), append ? "a" : "w");
  if (!f_) throw std::runtime_error(os_error("cannot open " + path));
  path_ = path;
  if (!append) {
    for (size_t i = 0; i < columns.size(); ++i) std::fprintf(f_, "%s%s", i ? "," : "", columns[i].c_str());
    std::fprintf(f_, "\n");
    if (std::fflush(f_) != 0) throw std::runtime_error(os_error("cannot write " + path));
  }
}

TimeSeries::~TimeSeries() {
  if (f_) std::fclose(f_);
}

TimeSeries::TimeSeries(TimeSeries&& o) noexcept : f_(o.f_), ncol_(o.ncol_), path_(std::move(o.path_)) { o.f_ = nullptr; }
TimeSeries& TimeSeries::operator=(TimeSeries&& o) noexcept {
  if (this != &o) {
    if (f_) std::fclose(f_);
    f_ = o.f_;
    ncol_ = o.ncol_;
    path_ = std::move(o.path_);
    o.f_ = nullptr;
  }
  return *this;
}

void TimeSeries::row(const std::vector<double>& values) {
  if (!f_) return;
  for (size_t i = 0; i < values.size(); ++i) std::fprintf(f_, "%s%.10g", i ? "," : "", values[i]);
  std::fprintf(f_, "\n");
  if (std::fflush(f_) != 0 || std::ferror(f_)) throw std::runtime_error(os_error("cannot write " + path_));
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", unsigned(c));
      o += b;
    } else {
      o += c;
    }
  }
  return o + "\"";
}

std::string json_number(double v, int precision) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

void JsonObject::add(const std::string& key, double v) { items_.emplace_back(key, json_number(v)); }
void JsonObject::add(const std::string& key, const std::string& v) { items_.emplace_back(key, json_string(v)); }
void JsonObject::add_raw(const std::string& key, const std::string& json) { items_.emplace_back(key, json); }

std::string JsonObject::str() const {
  std::string o = "{\n";
  for (size_t i = 0; i < items_.size(); ++i)
    o += "  " + json_string(items_[i].first) + ": " + items_[i].second + (i + 1 < items_.size() ? ",\n" : "\n");
  return o + "}\n";
}

}  // namespace turbid
