#include "core/config_reader.hpp"

#include <cmath>
#include <sstream>

namespace turbid {

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  std::ostringstream s;
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    s << "a value in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  } else if (has_lo) {
    s << "a value " << (lo_open ? "> " : ">= ") << lo;
  } else if (has_hi) {
    s << "a value " << (hi_open ? "< " : "<= ") << hi;
  } else {
    s << "a finite number";
  }
  return s.str();
}

namespace {
std::string show(const toml::node& n) {
  std::ostringstream s;
  if (n.is_string()) {
    s << '"' << n.value<std::string>().value_or("") << '"';
  } else if (n.is_table()) {
    s << "a table";
  } else {
    n.visit([&](const auto& v) { s << v; });
  }
  return s.str();
}
const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date/time";
  }
}
}  // namespace

TableReader::TableReader(toml::table& table, std::string path) : table_(&table), path_(std::move(path)) {}

std::string TableReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void TableReader::fail(std::string_view key, const std::string& what) const {
  throw ConfigError("key '" + key_path(key) + "': " + what);
}

bool TableReader::has(std::string_view key) const { return table_->contains(key); }

toml::node* TableReader::lookup(std::string_view key) {
  used_.insert(std::string(key));
  return table_->get(key);
}

double TableReader::real(std::string_view key, double fallback, Range allowed) {
  toml::node* n = lookup(key);
  if (!n) {
    table_->insert(key, fallback);
    return fallback;
  }
  if (!n->is_number()) fail(key, "expected a number, got " + std::string(type_name(*n)) + " " + show(*n));
  const double v = n->value<double>().value();
  if (!allowed.contains(v)) fail(key, "value " + show(*n) + " is out of range; allowed: " + allowed.describe());
  return v;
}

double TableReader::real_required(std::string_view key, Range allowed) {
  if (!table_->contains(key)) fail(key, "is required (" + allowed.describe() + ")");
  return real(key, 0.0, allowed);
}

long TableReader::integer(std::string_view key, long fallback, Range allowed) {
  toml::node* n = lookup(key);
  if (!n) {
    table_->insert(key, static_cast<int64_t>(fallback));
    return fallback;
  }
  if (!n->is_integer()) fail(key, "expected an integer, got " + std::string(type_name(*n)) + " " + show(*n));
  const long v = static_cast<long>(n->value<int64_t>().value());
  if (!allowed.contains(static_cast<double>(v)))
    fail(key, "value " + show(*n) + " is out of range; allowed: " + allowed.describe());
  return v;
}

bool TableReader::boolean(std::string_view key, bool fallback) {
  toml::node* n = lookup(key);
  if (!n) {
    table_->insert(key, fallback);
    return fallback;
  }
  if (!n->is_boolean()) fail(key, "expected true or false, got " + std::string(type_name(*n)) + " " + show(*n));
  return n->value<bool>().value();
}

std::string TableReader::text(std::string_view key, std::string fallback) {
  toml::node* n = lookup(key);
  if (!n) {
    table_->insert(key, fallback);
    return fallback;
  }
  if (!n->is_string()) fail(key, "expected a string, got " + std::string(type_name(*n)) + " " + show(*n));
  return n->value<std::string>().value();
}

std::string TableReader::choice(std::string_view key, std::string fallback,
                                std::initializer_list<std::string_view> allowed) {
  const std::string v = text(key, std::move(fallback));
  for (auto a : allowed)
    if (a == v) return v;
  std::string list;
  for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string("\"") + std::string(a) + "\"";
  fail(key, "value \"" + v + "\" is not one of: " + list);
}

std::vector<double> TableReader::reals(std::string_view key, std::vector<double> fallback, size_t n,
                                       Range allowed) {
  toml::node* node = lookup(key);
  if (!node) {
    toml::array a;
    for (double v : fallback) a.push_back(v);
    table_->insert(key, std::move(a));
    return fallback;
  }
  const toml::array* a = node->as_array();
  if (!a) fail(key, "expected an array of numbers, got " + std::string(type_name(*node)) + " " + show(*node));
  if ((n > 0 && a->size() != n) || a->empty())
    fail(key, "expected " + (n > 0 ? std::to_string(n) : std::string("at least 1")) + " numbers, got " +
                  std::to_string(a->size()) + " in " + show(*node));
  std::vector<double> out;
  for (const auto& e : *a) {
    if (!e.is_number()) fail(key, "every entry must be a number, got " + show(*node));
    const double v = e.value<double>().value();
    if (!allowed.contains(v)) fail(key, "entry " + show(e) + " is out of range; allowed: " + allowed.describe());
    out.push_back(v);
  }
  return out;
}

std::vector<long> TableReader::integers(std::string_view key, std::vector<long> fallback, size_t n,
                                        Range allowed) {
  toml::node* node = lookup(key);
  if (!node) {
    toml::array a;
    for (long v : fallback) a.push_back(static_cast<int64_t>(v));
    table_->insert(key, std::move(a));
    return fallback;
  }
  const toml::array* a = node->as_array();
  if (!a) fail(key, "expected an array of integers, got " + std::string(type_name(*node)) + " " + show(*node));
  if ((n > 0 && a->size() != n) || a->empty())
    fail(key, "expected " + (n > 0 ? std::to_string(n) : std::string("at least 1")) + " integers, got " +
                  std::to_string(a->size()) + " in " + show(*node));
  std::vector<long> out;
  for (const auto& e : *a) {
    if (!e.is_integer()) fail(key, "every entry must be an integer, got " + show(*node));
    const long v = static_cast<long>(e.value<int64_t>().value());
    if (!allowed.contains(static_cast<double>(v)))
      fail(key, "entry " + show(e) + " is out of range; allowed: " + allowed.describe());
    out.push_back(v);
  }
  return out;
}

TableReader TableReader::table(std::string_view key) {
  toml::node* n = lookup(key);
  if (!n) {
    table_->insert(key, toml::table{});
    n = table_->get(key);
  }
  if (!n->is_table()) fail(key, "expected a table ([" + key_path(key) + "]), got " + std::string(type_name(*n)));
  return TableReader(*n->as_table(), key_path(key));
}

std::vector<TableReader> TableReader::tables(std::string_view key) {
  toml::node* n = lookup(key);
  std::vector<TableReader> out;
  if (!n) return out;
  toml::array* a = n->as_array();
  if (!a) fail(key, "expected an array of tables ([[" + key_path(key) + "]]), got " + std::string(type_name(*n)));
  for (size_t i = 0; i < a->size(); ++i) {
    toml::table* t = (*a)[i].as_table();
    if (!t) fail(key, "entry " + std::to_string(i) + " is not a table");
    out.emplace_back(*t, key_path(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

void TableReader::finish() const {
  for (const auto& [k, v] : *table_) {
    if (used_.count(k.str())) continue;
    std::string known;
    for (const auto& u : used_) known += (known.empty() ? "" : ", ") + u;
    throw ConfigError("unknown key '" + key_path(k.str()) + "'" +
                      (known.empty() ? std::string(" (this table takes no keys)")
                                     : " (allowed here: " + known + ")"));
  }
}

void apply_override(toml::table& root, std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw ConfigError("--set expects key=value, got '" + std::string(assignment) + "'");
  const std::string path(assignment.substr(0, eq));
  const std::string value(assignment.substr(eq + 1));

  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{};
    parsed.insert("v", value);  // a bare word such as --set flow.les=wale
  }
  toml::node* new_value = parsed.get("v");

  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  toml::node* cur = &root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& p = parts[i];
    if (toml::table* t = cur->as_table()) {
      if (!t->contains(p)) t->insert(p, toml::table{});
      cur = t->get(p);
    } else if (toml::array* a = cur->as_array()) {
      size_t idx = 0;
      try {
        idx = std::stoul(p);
      } catch (...) {
        throw ConfigError("--set " + path + ": '" + p + "' must be an index into an array");
      }
      if (idx >= a->size()) throw ConfigError("--set " + path + ": index " + p + " is past the end of the array");
      cur = a->get(idx);
    } else {
      throw ConfigError("--set " + path + ": '" + parts[i - 1] + "' is not a table");
    }
  }
  toml::table* t = cur->as_table();
  if (!t) throw ConfigError("--set " + path + ": the parent of '" + parts.back() + "' is not a table");
  t->insert_or_assign(parts.back(), *new_value);
}

toml::table parse_case_file(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw ConfigError(s.str());
  }
}

std::string to_toml_string(const toml::table& t) {
  std::ostringstream s;
  s << t << "\n";
  return s.str();
}

namespace {
void flatten_into(const toml::node& n, const std::string& path, std::map<std::string, std::string>& out) {
  if (const toml::table* t = n.as_table()) {
    for (const auto& [k, v] : *t) flatten_into(v, path.empty() ? std::string(k.str()) : path + "." + std::string(k.str()), out);
    return;
  }
  if (const toml::array* a = n.as_array(); a && a->is_array_of_tables()) {
    for (size_t i = 0; i < a->size(); ++i) flatten_into(*a->get(i), path + "." + std::to_string(i), out);
    return;
  }
  std::ostringstream s;
  n.visit([&s](const auto& v) { s << v; });
  out[path] = s.str();
}
}  // namespace

std::map<std::string, std::string> flatten_toml(const toml::table& t) {
  std::map<std::string, std::string> out;
  flatten_into(t, "", out);
  return out;
}

}  // namespace turbid
