#pragma once
// Typed, validated reading of a TOML case file.
//
// A TableReader wraps one TOML table. Each accessor names a key, its default and what values are
// allowed; a missing key gets its default written back into the table, so that after parsing the
// table *is* the fully resolved configuration. finish() rejects keys nobody asked for. Every
// error names the full key path, the offending value and what is allowed, and is thrown as
// ConfigError (the CLI turns it into exit status 2).
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace turbid {

struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An interval of allowed values, with a readable description for error messages.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool contains(double v) const;
  std::string describe() const;
  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range nonnegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range at_least(double a) { return {a, std::numeric_limits<double>::infinity(), false, false}; }
};

class TableReader {
 public:
  TableReader(toml::table& table, std::string path);

  bool has(std::string_view key) const;
  // Marks a key as read elsewhere (a section another reader validates), so finish() accepts it.
  void leave_to_others(std::string_view key) { used_.insert(std::string(key)); }
  double real(std::string_view key, double fallback, Range allowed = Range::any());
  double real_required(std::string_view key, Range allowed = Range::any());
  long integer(std::string_view key, long fallback, Range allowed = Range::any());
  bool boolean(std::string_view key, bool fallback);
  std::string text(std::string_view key, std::string fallback);
  std::string choice(std::string_view key, std::string fallback,
                     std::initializer_list<std::string_view> allowed);
  // Arrays of numbers; n = 0 accepts any length >= 1.
  std::vector<double> reals(std::string_view key, std::vector<double> fallback, size_t n = 0,
                            Range allowed = Range::any());
  std::vector<long> integers(std::string_view key, std::vector<long> fallback, size_t n = 0,
                             Range allowed = Range::any());
  // A sub-table (created empty when missing).
  TableReader table(std::string_view key);
  // An array of tables ([[key]] blocks); empty when missing.
  std::vector<TableReader> tables(std::string_view key);

  // Throws if the table holds keys that were never read.
  void finish() const;
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  std::string key_path(std::string_view key) const;
  toml::table& raw() { return *table_; }

 private:
  toml::node* lookup(std::string_view key);
  toml::table* table_;
  std::string path_;
  std::set<std::string, std::less<>> used_;
};

// Applies a command-line override "a.b.c=value" to a parsed document. The value is read as a
// TOML value (numbers, booleans, arrays, quoted strings); anything that does not parse as TOML
// is taken as a bare string. A numeric path segment indexes an array of tables (scalars.0.name).
void apply_override(toml::table& root, std::string_view assignment);

// Parses a case file; throws ConfigError with file, line and column on a syntax error.
toml::table parse_case_file(const std::string& path);

std::string to_toml_string(const toml::table& t);

// Every value of a document by its dotted path (arrays of tables by index: scalars.0.name), as
// TOML text; for comparing two resolved configurations key by key.
std::map<std::string, std::string> flatten_toml(const toml::table& t);

}  // namespace turbid
