#include "core/result_check.h"

#include <cmath>
#include <optional>
#include <utility>

#include "core/errors.h"
#include "core/format.h"

namespace granlab::result {

namespace {

// The JSON pointer and value of the first non-finite number below `j`.
std::optional<std::pair<std::string, double>> first_non_finite(const nlohmann::json& j, const std::string& at) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) return std::make_pair(at.empty() ? "/" : at, j.get<double>());
  std::optional<std::pair<std::string, double>> found;
  if (j.is_object())
    for (auto it = j.begin(); it != j.end() && !found; ++it) found = first_non_finite(*it, at + "/" + it.key());
  else if (j.is_array())
    for (std::size_t i = 0; i < j.size() && !found; ++i) found = first_non_finite(j[i], at + "/" + std::to_string(i));
  return found;
}

}  // namespace

void check_finite(const nlohmann::json& j, const std::string& what) {
  if (const auto bad = first_non_finite(j, ""))
    throw ResultError(what + ": the result " + bad->first + " is " + short_number(bad->second) +
                      ", not a finite number; nothing is reported");
}

void check_positive(double v, const std::string& what, const std::string& unit) {
  if (!(std::isfinite(v) && v > 0))
    throw ResultError(what + " is " + short_number(v) + (unit.empty() ? "" : " " + unit) +
                      "; it must be finite and > 0, so nothing is reported");
}

}  // namespace granlab::result
