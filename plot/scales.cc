#include "plot/scales.h"

#include <cstdio>

namespace granlab::plot::detail {

std::string minus_sign(std::string s) {  // a typographic minus reads better than '-'
  for (std::size_t i = s.find('-'); i != std::string::npos; i = s.find('-', i + 3)) s.replace(i, 1, "\u2212");
  return s;
}

TickSet linear_ticks(double lo, double hi, int target) {
  TickSet out;
  const double raw = (hi - lo) / std::max(target, 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double step = (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * mag;
  const double biggest = std::max(std::abs(lo), std::abs(hi));
  int e = 0;
  if (biggest >= 1e4 || biggest < 1e-2) e = static_cast<int>(std::floor(std::log10(biggest)));
  const double unit = std::pow(10.0, e);
  const int digits = std::max(0, -static_cast<int>(std::floor(std::log10(step / unit) + 1e-9)));
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1) {
    const double v = k * step;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, std::abs(v) < 1e-12 * step ? 0.0 : v / unit);
    out.ticks.push_back({v, {minus_sign(buf), ""}, true});
  }
  if (e != 0) out.factor = {"\u00d710", minus_sign(std::to_string(e))};
  return out;
}

Label log_label(int m, int k, bool plain) {
  char buf[32];
  if (plain) {
    std::snprintf(buf, sizeof buf, "%.*f", std::max(0, -k), m * std::pow(10.0, k));
    return {buf, ""};
  }
  if (m == 1) return {"10", minus_sign(std::to_string(k))};
  std::snprintf(buf, sizeof buf, "%d\u00d710", m);
  return {buf, minus_sign(std::to_string(k))};
}

TickSet log_ticks(double lo, double hi) {
  TickSet out;
  const double span = std::log10(hi / lo);
  const int k_lo = static_cast<int>(std::floor(std::log10(lo))), k_hi = static_cast<int>(std::floor(std::log10(hi) + 1e-9));
  const bool plain = k_lo >= -2 && k_hi <= 3;
  const bool label_25 = span < (plain ? 3.0 : 1.5);
  const int every = std::max(1, static_cast<int>(std::ceil(span / 8.0)));
  const auto inside = [&](double v) { return v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9); };
  bool has_decade = false;
  for (int k = k_lo; k <= k_hi + 1; ++k) has_decade |= inside(std::pow(10.0, k));
  for (int k = k_lo; k <= k_hi; ++k)
    for (int m = 1; m <= 9; ++m) {
      const double v = m * std::pow(10.0, k);
      if (!inside(v)) continue;
      const bool labelled = m == 1 ? k % every == 0 : (label_25 && (m == 2 || m == 5)) || !has_decade;
      out.ticks.push_back({v, labelled ? log_label(m, k, plain) : Label{}, m == 1});
    }
  return out;
}

TickSet ticks_for(const Scale& s, double length_px, double px_per_tick) {
  if (s.log) return log_ticks(s.lo, s.hi);
  return linear_ticks(s.lo, s.hi, std::max(2, static_cast<int>(length_px / px_per_tick)));
}

Range finish_range(Range data, bool log, double pad, std::optional<double> fix_lo, std::optional<double> fix_hi) {
  const auto usable = [&](std::optional<double> v) { return v && std::isfinite(*v) && (!log || *v > 0); };
  if (data.empty()) data = log ? Range{1, 10} : Range{0, 1};
  double lo = log ? std::log10(data.lo) : data.lo, hi = log ? std::log10(data.hi) : data.hi;
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double d = log ? 0.5 : (lo != 0 ? 0.1 * std::abs(lo) : 1.0);
    lo -= d, hi += d;
  } else {
    const double span = hi - lo;
    lo -= pad * span, hi += pad * span;
  }
  Range r{log ? std::pow(10.0, lo) : lo, log ? std::pow(10.0, hi) : hi};
  if (usable(fix_lo)) r.lo = *fix_lo;
  if (usable(fix_hi)) r.hi = *fix_hi;
  if (!(r.hi > r.lo)) r.hi = log ? r.lo * 10 : r.lo + 1;
  return r;
}

DataRanges data_ranges(const std::vector<Series>& series, bool logx, bool logy) {
  DataRanges r;
  for (const Series& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || (logx && s.x[i] <= 0) || (logy && s.y[i] <= 0))
        continue;
      r.x.add(s.x[i]);
      r.y.add(s.y[i]);
    }
    r.markers |= s.style == Series::Style::Markers || s.style == Series::Style::LineMarkers;
  }
  return r;
}

}  // namespace granlab::plot::detail
