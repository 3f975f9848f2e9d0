#pragma once
// Raw binary streams of the checkpoints (native byte order, the machine that wrote them): values,
// length-prefixed arrays and strings. A read past the end throws with the file's name.
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace turbid {

struct BinaryWriter {
  std::ostream& out;
  template <class T>
  void put(const T& v) { out.write(reinterpret_cast<const char*>(&v), sizeof v); }
  template <class Vec>  // any contiguous array: std::vector, whatever its allocator
  void put_vec(const Vec& v) {
    put(std::uint64_t(v.size()));
    out.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(typename Vec::value_type)));
  }
  void put_str(const std::string& s) {
    put(std::uint64_t(s.size()));
    out.write(s.data(), std::streamsize(s.size()));
  }
};

struct BinaryReader {
  std::ifstream f;
  std::string path;  // for the messages
  std::string what = "checkpoint";
  template <class T>
  T get() {
    T v{};
    f.read(reinterpret_cast<char*>(&v), sizeof v);
    check();
    return v;
  }
  template <class T = double>
  std::vector<T> get_vec() {
    const auto n = get<std::uint64_t>();
    if (n > (std::uint64_t(1) << 40) / sizeof(T)) throw std::runtime_error(what + " " + path + " is corrupt");
    std::vector<T> v(n);
    f.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
    check();
    return v;
  }
  template <class T>
  void read_into(std::vector<T>& v) { v = get_vec<T>(); }
  std::string get_str() {
    const auto n = get<std::uint64_t>();
    if (n > (std::uint64_t(1) << 32)) throw std::runtime_error(what + " " + path + " is corrupt");
    std::string s(n, '\0');
    f.read(s.data(), std::streamsize(n));
    check();
    return s;
  }
  void check() const {
    if (!f) throw std::runtime_error(what + " " + path + " is truncated");
  }
};

}  // namespace turbid
