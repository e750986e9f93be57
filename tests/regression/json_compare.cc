#include "tests/regression/json_compare.h"

#include <cmath>
#include <cstdio>

namespace granlab::regression {

namespace {

// A key as a JSON pointer token (RFC 6901: ~ and / escaped).
std::string token(const std::string& key) {
  std::string t;
  for (const char c : key) {
    if (c == '~') t += "~0";
    else if (c == '/') t += "~1";
    else t += c;
  }
  return t;
}

std::string brief(const Json& j) {
  std::string s = j.dump();
  return s.size() > 80 ? s.substr(0, 77) + "..." : s;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  if (from.empty()) return s;
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

bool skipped(const std::string& key, const CompareOptions& o) { return std::regex_search(key, o.skip); }

void compare_numbers(const Json& ref, const Json& now, const std::string& where, const CompareOptions& o,
                     std::vector<Difference>& out) {
  const double r = ref.get<double>(), n = now.get<double>();
  if (r == n || std::abs(n - r) <= o.relative * std::abs(r)) return;
  char what[160];
  std::snprintf(what, sizeof what, "reference %.17g, now %.17g (relative %.2e > %.0e)", r, n,
                r != 0 ? std::abs(n - r) / std::abs(r) : INFINITY, o.relative);
  out.push_back({where, what});
}

void walk(const Json& ref, const Json& now, const std::string& where, const CompareOptions& o,
          std::vector<Difference>& out) {
  if (ref.is_object() && now.is_object()) {
    for (const auto& [key, value] : ref.items()) {
      if (skipped(key, o)) continue;
      if (!now.contains(key)) out.push_back({where + "/" + token(key), "missing now"});
      else walk(value, now[key], where + "/" + token(key), o, out);
    }
    for (const auto& [key, value] : now.items())
      if (!skipped(key, o) && !ref.contains(key)) out.push_back({where + "/" + token(key), "new key: " + brief(value)});
  } else if (ref.is_array() && now.is_array()) {
    if (ref.size() != now.size())
      out.push_back({where, std::to_string(ref.size()) + " items in the reference, " + std::to_string(now.size()) + " now"});
    for (std::size_t i = 0; i < std::min(ref.size(), now.size()); ++i)
      walk(ref[i], now[i], where + "/" + std::to_string(i), o, out);
  } else if (ref.is_number() && now.is_number()) {
    compare_numbers(ref, now, where, o, out);
  } else if (ref != now) {
    out.push_back({where, "reference " + brief(ref) + ", now " + brief(now)});
  }
}

}  // namespace

Json normalise(const Json& output, const std::vector<std::pair<std::string, std::string>>& paths,
               const std::regex& skip) {
  if (output.is_string()) {
    std::string s = output.get<std::string>();
    for (const auto& [from, to] : paths) s = replace_all(s, from, to);
    return s;
  }
  if (output.is_array()) {
    Json a = Json::array();
    for (const Json& item : output) a.push_back(normalise(item, paths, skip));
    return a;
  }
  if (output.is_object()) {
    Json o = Json::object();
    for (const auto& [key, value] : output.items())
      if (!std::regex_search(key, skip)) o[key] = normalise(value, paths, skip);
    return o;
  }
  return output;
}

std::vector<Difference> compare(const Json& reference, const Json& now, const std::string& where,
                                const CompareOptions& o) {
  std::vector<Difference> out;
  const Json::json_pointer at(where);
  if (!reference.contains(at)) out.push_back({where, "not in the reference file"});
  else if (!now.contains(at)) out.push_back({where, "missing now"});
  else walk(reference.at(at), now.at(at), where, o, out);
  return out;
}

}  // namespace granlab::regression
