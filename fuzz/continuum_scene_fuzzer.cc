// The continuum scene reader on arbitrary bytes: it loads or ends in InputError.
#include "continuum/scene.h"
#include "core/errors.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    granlab::continuum::read_scene(granlab::fuzz::write_input(data, size, ".toml"));
  } catch (const granlab::InputError&) {
  }
  return 0;
}
