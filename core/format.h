// Text forms of numbers. exact_number reads back to the same double (17 significant
// digits): it is used where parameter values become scene overrides and cache keys.
// short_number is the shortest text that still reads back exactly: it is used in messages.
#pragma once
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace granlab {

inline std::string exact_number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

inline std::string short_number(double v) {
  char buf[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace granlab
