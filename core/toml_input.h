// The one reader of granlab's TOML input files (DEM scenes, continuum scenes, study files)
// and of `--set` overrides, with one error format:
//   FILE: key 'TABLE.KEY': what is wrong; allowed: what is allowed
// Every table is read through a TableReader, which remembers the keys it was asked about and
// reports the first one nobody asked about as unknown.
#pragma once
#include <toml++/toml.h>

#include <array>
#include <cstdint>
#include <set>
#include <string>
#include <vector>
#include "core/enum_names.h"

namespace granlab::input {

// Reads a TOML file and applies "dotted.key=value" overrides (the value is read as TOML:
// 1e10, true, "text", [0, 1]; anything else is taken as a bare string). `what` names the
// kind of file in the messages ("scene", "study").
toml::table read_toml_file(const std::string& path, const std::string& what,
                           const std::vector<std::string>& overrides = {});
void apply_override(toml::table& root, const std::string& file, const std::string& set);

class TableReader {
 public:
  // t may be null (the table is absent): every key then takes its default.
  TableReader(std::string file, const toml::table* t, std::string prefix);

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string full(const std::string& key) const;
  const std::string& file() const { return file_; }
  bool present() const { return t_ != nullptr; }
  bool has(const std::string& key);
  const toml::node* node(const std::string& key);

  // A real number in [lo, hi] (open at an end when the flag says so); finite always.
  double real(const std::string& key, double def, double lo, double hi, bool lo_open = false, bool hi_open = false);
  // The same over [lo, hi] with the allowed range described in words.
  double real_described(const std::string& key, double def, double lo, double hi, const std::string& allowed);
  int64_t integer(const std::string& key, int64_t def, int64_t lo, int64_t hi);
  bool boolean(const std::string& key, bool def);
  std::string string(const std::string& key, const std::string& def);
  std::string choice(const std::string& key, const std::string& def, const std::vector<std::string>& allowed);
  // choice over an enumeration's words (core/enum_names.h), as the enum.
  template <class E, std::size_t N>
  E choice_of(const std::string& key, E def, const char* const (&names)[N]) {
    return enum_of<E>(choice(key, name_of(def, names), words_of(names)), names);
  }
  std::vector<double> reals(const std::string& key, std::size_t count, std::vector<double> def);
  template <std::size_t N>
  std::array<double, N> reals(const std::string& key, std::array<double, N> def) {
    const std::vector<double> v = reals(key, N, std::vector<double>(def.begin(), def.end()));
    std::array<double, N> out{};
    for (std::size_t k = 0; k < N; ++k) out[k] = v[k];
    return out;
  }
  // An array of [x, y] pairs (empty when absent).
  std::vector<std::array<double, 2>> points(const std::string& key);
  std::vector<std::string> strings(const std::string& key);
  // A non-empty array of integers in [lo, hi], or def when absent.
  std::vector<int64_t> integers(const std::string& key, std::vector<int64_t> def, int64_t lo, int64_t hi);
  const toml::table* table(const std::string& key);
  const toml::array* array_of_tables(const std::string& key);
  // Throws for the first key of this table that nothing read.
  void finish() const;

  static std::string describe(const toml::node& n);
  static std::string list(const std::vector<std::string>& items, bool quoted);

 private:
  std::string file_;
  const toml::table* t_;
  std::string prefix_;
  std::set<std::string> seen_;
};

}  // namespace granlab::input
