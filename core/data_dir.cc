#include "core/data_dir.h"

#include <cstdlib>

namespace granlab {

std::string data_dir() {
  const char* env = std::getenv("GRANLAB_DATA_DIR");
  return env && *env ? env : GRANLAB_SOURCE_DATA_DIR;
}

}  // namespace granlab
