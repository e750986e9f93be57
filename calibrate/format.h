// Text form of a number that reads back to the same double (17 significant digits): used
// where parameter values become scene overrides and cache keys.
#pragma once
#include <sstream>
#include <string>

namespace granlab::calibrate {

inline std::string exact_number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace granlab::calibrate
