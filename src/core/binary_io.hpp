#pragma once
// Raw binary streams of the checkpoints (native byte order, the machine that wrote them): values,
// length-prefixed arrays and strings. A read past the end throws with the file's name.
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace turbid {

// A file that cannot be what it claims (truncated, a length or count it cannot hold).
struct CorruptFile : std::runtime_error {
  using std::runtime_error::runtime_error;
};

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
    check_length(n, sizeof(T));
    std::vector<T> v(n);
    f.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
    check();
    return v;
  }
  template <class T>
  void read_into(std::vector<T>& v) { v = get_vec<T>(); }
  std::string get_str() {
    const auto n = get<std::uint64_t>();
    check_length(n, 1);
    std::string s(n, '\0');
    f.read(s.data(), std::streamsize(n));
    check();
    return s;
  }
  // A stored length longer than what is left of the file is corruption (not an allocation of
  // up to 2^64 bytes that fails with std::bad_alloc or std::length_error).
  void check_length(std::uint64_t n, std::size_t item) {
    const auto here = f.tellg();
    f.seekg(0, std::ios::end);
    const auto end = f.tellg();
    f.seekg(here);
    const auto left = std::uint64_t(end - here);
    if (n > left / item)
      throw CorruptFile(what + " " + path + " is corrupt: an array of " + std::to_string(n) +
                               " values where " + std::to_string(left) + " bytes are left");
  }
  void check() const {
    if (!f) throw CorruptFile(what + " " + path + " is truncated");
  }
};

}  // namespace turbid
