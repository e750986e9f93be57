// Small sample statistics shared by the fits.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

namespace granlab::calibrate::detail {

inline double mean(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return x.empty() ? 0.0 : s / static_cast<double>(x.size());
}

// Sample covariance (denominator n - 1); 0 for fewer than two values.
inline double sample_cov(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 2) return 0.0;
  const double mx = mean(x), my = mean(y);
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) s += (x[i] - mx) * (y[i] - my);
  return s / static_cast<double>(x.size() - 1);
}

// Sample standard deviation; rounding-level scatter (below 1e-12 of the mean) counts as none.
inline double sample_std(const std::vector<double>& x) {
  const double sd = std::sqrt(std::max(0.0, sample_cov(x, x)));
  return sd > 1e-12 * std::abs(mean(x)) ? sd : 0.0;
}

}  // namespace granlab::calibrate::detail
