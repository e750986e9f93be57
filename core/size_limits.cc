#include "core/size_limits.h"

#include <unistd.h>

#include <cstdio>

#include "core/errors.h"

namespace granlab {

namespace {

constexpr double kGiB = double(1ull << 30);

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 8 * kGiB;
}

}  // namespace

SizeLimits::SizeLimits() : memory_bytes(0.5 * physical_memory_bytes()) {}

SizeLimits read_limits(input::TableReader& top) {
  SizeLimits l;
  const toml::table* t = top.table("limits");
  if (!t) return l;
  input::TableReader r(top.file(), t, "limits");
  l.memory_bytes = r.real("memory_gib", l.memory_bytes / kGiB, 0, 1e6, true) * kGiB;
  l.steps = r.real("steps", l.steps, 1, 1e18);
  r.finish();
  return l;
}

std::string memory_text(double bytes) {
  char buf[32];
  if (bytes >= kGiB) std::snprintf(buf, sizeof buf, "%.3g GiB", bytes / kGiB);
  else std::snprintf(buf, sizeof buf, "%.3g MiB", bytes / double(1 << 20));
  return buf;
}

std::string count_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

void check_memory(double bytes, const std::string& what, const SizeLimits& limits, const std::string& source,
                  const std::string& otherwise) {
  if (bytes <= limits.memory_bytes) return;
  throw InputError(source + " needs " + what + "; limit: " + memory_text(limits.memory_bytes) +
                   " (key 'limits.memory_gib', default half the physical memory); raise it with --set "
                   "limits.memory_gib=" + count_text(1.1 * bytes / kGiB) + " or " + otherwise);
}

void check_steps(double steps, double dt_s, const SizeLimits& limits, const std::string& source) {
  if (steps <= limits.steps) return;
  throw InputError(source + " takes " + count_text(steps) + " steps of " + count_text(dt_s) + " s; limit: " +
                   count_text(limits.steps) + " steps (key 'limits.steps'); raise it with --set limits.steps=" +
                   count_text(steps) + " or shorten time.duration_s / time.steps");
}

}  // namespace granlab
