#include "core/toml_input.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "core/format.h"
#include "core/input_file.h"

namespace granlab::input {

toml::table read_toml_file(const std::string& path, const std::string& what,
                           const std::vector<std::string>& overrides) {
  open_input(path, what);
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": malformed TOML: "
      << e.description();
    throw InputError(s.str());
  }
  for (const auto& s : overrides) apply_override(root, path, s);
  return root;
}

void apply_override(toml::table& root, const std::string& file, const std::string& set) {
  const auto eq = set.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(file + ": --set '" + set + "': expected key=value (e.g. bond.E_Pa=1e10)");
  const std::string key = set.substr(0, eq), text = set.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    // Not a TOML value: taken as a string, unless it is a number beyond a double's range
    // (1e999), which TOML refuses and which must not read as a string.
    char* end = nullptr;
    std::strtod(text.c_str(), &end);
    if (!text.empty() && end && *end == '\0')
      throw InputError(file + ": --set '" + set + "': value " + text + " is not a finite number");
    parsed = toml::table{{"v", text}};
  }
  toml::table* t = &root;
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw InputError(file + ": --set '" + set + "': empty key component");
    if (dot == std::string::npos) {
      t->insert_or_assign(part, *parsed.get("v"));
      return;
    }
    if (!t->contains(part)) t->insert(part, toml::table{});
    t = t->get(part)->as_table();
    if (!t) throw InputError(file + ": --set '" + set + "': '" + part + "' is not a table");
    start = dot + 1;
  }
}

TableReader::TableReader(std::string file, const toml::table* t, std::string prefix)
    : file_(std::move(file)), t_(t), prefix_(std::move(prefix)) {}

void TableReader::fail(const std::string& key, const std::string& what) const {
  throw InputError(file_ + ": key '" + full(key) + "': " + what);
}

std::string TableReader::full(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

bool TableReader::has(const std::string& key) {
  seen_.insert(key);
  return t_ && t_->contains(key);
}

const toml::node* TableReader::node(const std::string& key) {
  seen_.insert(key);
  return t_ ? t_->get(key) : nullptr;
}

namespace {
bool number_of(const toml::node& n, double& v) {
  if (auto d = n.value_exact<double>()) v = *d;
  else if (auto i = n.value_exact<int64_t>()) v = double(*i);
  else return false;
  return true;
}
}  // namespace

double TableReader::real(const std::string& key, double def, double lo, double hi, bool lo_open, bool hi_open) {
  const std::string allowed = (lo_open ? "(" : "[") + short_number(lo) + ", " + short_number(hi) + (hi_open ? ")" : "]");
  const toml::node* n = node(key);
  if (!n) return def;
  double v = 0;
  if (!number_of(*n, v)) fail(key, "expected a number, got " + describe(*n) + "; allowed: " + allowed);
  const bool ok = (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi) && std::isfinite(v);
  if (!ok) fail(key, "value " + short_number(v) + " is out of range; allowed: " + allowed);
  return v;
}

double TableReader::real_described(const std::string& key, double def, double lo, double hi, const std::string& allowed) {
  const toml::node* n = node(key);
  if (!n) return def;
  double v = 0;
  if (!number_of(*n, v)) fail(key, "expected a number, got " + describe(*n) + "; allowed: " + allowed);
  if (!(v >= lo && v <= hi && std::isfinite(v))) fail(key, "value " + short_number(v) + " is out of range; allowed: " + allowed);
  return v;
}

int64_t TableReader::integer(const std::string& key, int64_t def, int64_t lo, int64_t hi) {
  const toml::node* n = node(key);
  if (!n) return def;
  const std::string allowed = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  auto i = n->value_exact<int64_t>();
  if (!i) fail(key, "expected an integer, got " + describe(*n) + "; allowed: " + allowed);
  if (*i < lo || *i > hi) fail(key, "value " + std::to_string(*i) + " is out of range; allowed: " + allowed);
  return *i;
}

bool TableReader::boolean(const std::string& key, bool def) {
  const toml::node* n = node(key);
  if (!n) return def;
  auto b = n->value_exact<bool>();
  if (!b) fail(key, "expected true or false, got " + describe(*n));
  return *b;
}

std::string TableReader::string(const std::string& key, const std::string& def) {
  const toml::node* n = node(key);
  if (!n) return def;
  auto s = n->value_exact<std::string>();
  if (!s) fail(key, "expected a string, got " + describe(*n));
  return *s;
}

std::string TableReader::choice(const std::string& key, const std::string& def, const std::vector<std::string>& allowed) {
  const toml::node* n = node(key);
  if (!n) return def;
  auto s = n->value_exact<std::string>();
  if (!s) fail(key, "expected a string, got " + describe(*n) + "; allowed: " + list(allowed, true));
  if (std::find(allowed.begin(), allowed.end(), *s) == allowed.end())
    fail(key, "value \"" + *s + "\" is not allowed; allowed: " + list(allowed, true));
  return *s;
}

std::vector<double> TableReader::reals(const std::string& key, std::size_t count, std::vector<double> def) {
  const toml::node* n = node(key);
  if (!n) return def;
  const toml::array* a = n->as_array();
  if (!a || a->size() != count) fail(key, "expected an array of " + std::to_string(count) + " numbers");
  std::vector<double> out(count);
  for (std::size_t k = 0; k < count; ++k) {
    if (!number_of(*a->get(k), out[k])) fail(key, "expected numbers in the array, got " + describe(*a->get(k)));
    if (!std::isfinite(out[k])) fail(key, "non-finite value in the array; allowed: finite numbers");
  }
  return out;
}

std::vector<std::array<double, 2>> TableReader::points(const std::string& key) {
  std::vector<std::array<double, 2>> out;
  const toml::node* n = node(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "expected an array of [x, y] pairs, got " + describe(*n));
  for (const auto& e : *a) {
    const toml::array* xy = e.as_array();
    std::array<double, 2> p{};
    if (!xy || xy->size() != 2 || !number_of(*xy->get(0), p[0]) || !number_of(*xy->get(1), p[1]) ||
        !std::isfinite(p[0]) || !std::isfinite(p[1]))
      fail(key, "expected an array of [x, y] pairs of finite numbers");
    out.push_back(p);
  }
  return out;
}

std::vector<std::string> TableReader::strings(const std::string& key) {
  std::vector<std::string> out;
  const toml::node* n = node(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "expected an array of strings, got " + describe(*n));
  for (const auto& e : *a) {
    auto s = e.value_exact<std::string>();
    if (!s) fail(key, "expected an array of strings, got an element " + describe(e));
    out.push_back(*s);
  }
  return out;
}

std::vector<int64_t> TableReader::integers(const std::string& key, std::vector<int64_t> def, int64_t lo, int64_t hi) {
  const toml::node* n = node(key);
  if (!n) return def;
  const toml::array* a = n->as_array();
  if (!a || a->empty()) fail(key, "expected a non-empty array of integers");
  std::vector<int64_t> out;
  for (const auto& e : *a) {
    auto v = e.value_exact<int64_t>();
    if (!v) fail(key, "expected a non-empty array of integers, got an element " + describe(e));
    if (*v < lo || *v > hi)
      fail(key, "value " + std::to_string(*v) + " is out of range; allowed: integers in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
    out.push_back(*v);
  }
  return out;
}

const toml::table* TableReader::table(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return nullptr;
  if (!n->is_table()) fail(key, "expected a table ([" + full(key) + "]), got " + describe(*n));
  return n->as_table();
}

const toml::array* TableReader::array_of_tables(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return nullptr;
  if (!n->is_array_of_tables()) fail(key, "expected an array of tables ([[" + full(key) + "]])");
  return n->as_array();
}

void TableReader::finish() const {
  if (!t_) return;
  for (auto&& [k, v] : *t_) {
    const std::string key(k.str());
    if (!seen_.count(key))
      throw InputError(file_ + ": unknown key '" + full(key) + "'; allowed here: " +
                       list(std::vector<std::string>(seen_.begin(), seen_.end()), false));
  }
}

std::string TableReader::describe(const toml::node& n) {
  std::ostringstream s;
  s << n.type();
  if (n.is_value()) {
    s << " ";
    n.visit([&](auto&& v) { s << v; });
  }
  return s.str();
}

std::string TableReader::list(const std::vector<std::string>& items, bool quoted) {
  std::string out;
  for (const auto& a : items) out += (out.empty() ? "" : ", ") + (quoted ? "\"" + a + "\"" : a);
  return out;
}

}  // namespace granlab::input
