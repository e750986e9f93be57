// Scales, ticks and ranges of the plots: the arithmetic of an axis, apart from drawing.
#pragma once
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "plot/plot.h"

namespace granlab::plot::detail {

// A label with an optional superscript, as in "10" "-3" or "x10" "4".
struct Label {
  std::string base, sup;
};

std::string minus_sign(std::string s);

// --- Scales and ticks ---------------------------------------------------------------------

struct Scale {
  double lo = 0, hi = 1;  // data units; both > 0 on a log axis
  bool log = false;
  double p0 = 0, p1 = 1;  // pixels of lo and hi
  double t(double v) const { return log ? std::log10(v) : v; }
  bool drawable(double v) const { return std::isfinite(v) && (!log || v > 0.0); }
  double operator()(double v) const {
    const double f = (t(v) - t(lo)) / (t(hi) - t(lo));
    return std::clamp(p0 + f * (p1 - p0), -1e6, 1e6);  // keep cairo's fixed point in range
  }
};

struct Tick {
  double value;
  Label label;  // empty base: a minor tick without label
  bool major;
};

struct TickSet {
  std::vector<Tick> ticks;
  Label factor;  // common factor of a linear axis ("x10^-4"), empty if none
};

// Linear: the step is 1, 2 or 5 times a power of ten giving about `target` intervals.
TickSet linear_ticks(double lo, double hi, int target);

// A power of ten times m (1..9): plain digits ("0.02", "500") when the axis stays within
// 10^-2..10^3, otherwise "10^k" and "m x 10^k". One style per axis.
Label log_label(int m, int k, bool plain);

// Log: decades, minor ticks at 2..9 of each. Decades are labelled (every n-th when there
// are many); 2 and 5 too when the axis spans under three decades of plain numbers or under
// 1.5 of scientific ones (their labels are longer); every minor tick when no decade shows.
TickSet log_ticks(double lo, double hi);

TickSet ticks_for(const Scale& s, double length_px, double px_per_tick);

// --- Ranges -------------------------------------------------------------------------------

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  bool empty() const { return !(lo <= hi); }
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
};

// The drawn range: data (with `pad` of the span each side) unless the axes fix a limit.
// A degenerate range is widened; on a log axis everything is in decades.
Range finish_range(Range data, bool log, double pad, std::optional<double> fix_lo, std::optional<double> fix_hi);

struct DataRanges {
  Range x, y;
  bool markers = false;
};

DataRanges data_ranges(const std::vector<Series>& series, bool logx, bool logy);

}  // namespace granlab::plot::detail
