// The crack-length list of `griffith --cracks` and `compare --large-cracks` on arbitrary
// text: a list of lengths within bounds, or InputError.
#include "core/errors.h"
#include "lab/crack_list.h"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<int> n = granlab::lab::parse_crack_list("--cracks", text, 57);
    for (int k : n)
      if (k < 1 || k > 57) std::abort();  // a length outside the bounds it promised
  } catch (const granlab::InputError&) {
  }
  return 0;
}
