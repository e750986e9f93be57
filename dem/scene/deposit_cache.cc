#include "dem/scene/deposit_cache.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "dem/deposit.h"
#include "dem/scene/hdf5_io.h"

namespace granlab::dem {

namespace {

// Every parameter the deposit depends on, at full precision.
std::string cache_key(const DepositSpec& d, double R, double rho) {
  std::ostringstream key;
  key.precision(17);
  key << "deposit-v1 count=" << d.count << " width=" << d.width_m << " spread=" << d.radius_spread
      << " seed=" << d.seed << " inflate=" << d.inflate_m << " friction=" << d.friction
      << " settle=" << d.settle_time_s << " R=" << R << " rho=" << rho;
  return key.str();
}

std::string cache_dir() {
  const char* env = std::getenv("GRANLAB_CACHE_DIR");
  std::string dir = env ? env : "";
  if (dir.empty()) {
    const char* home = std::getenv("HOME");
    dir = std::string(home ? home : "/tmp") + "/.cache/granlab";
  }
  return dir;
}

// The file is named by the FNV-1a 64 hash of the key; the key itself is stored inside and
// checked on reading, so a collision only misses the cache.
std::string cache_file(const std::string& dir, const std::string& key) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : key) h = (h ^ ch) * 1099511628211ull;
  char name[40];
  std::snprintf(name, sizeof name, "/sample-%016llx.h5", static_cast<unsigned long long>(h));
  return dir + name;
}

}  // namespace

void deposit_cached(World& w, const DepositSpec& d, double R, double rho) {
  const std::string key = cache_key(d, R, rho);
  const std::string dir = cache_dir();
  if (dir == "off") {
    deposit_sample(w, d, R, rho);
    return;
  }
  const std::string path = cache_file(dir, key);
  double width = 0;
  if (read_sample_h5(path, key, w.p, width)) return;
  deposit_sample(w, d, R, rho);
  try {
    std::filesystem::create_directories(dir);
    write_sample_h5(path, w.p, key, d.width_m);
  } catch (const std::exception&) {
    // An unwritable cache only costs time.
  }
}

}  // namespace granlab::dem
