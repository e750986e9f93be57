// The DEM scene reader on arbitrary bytes, and `--set` overrides on a valid scene: every
// input either loads or ends in InputError (anything else escapes and libFuzzer reports it).
#include "core/data_dir.h"
#include "core/errors.h"
#include "dem/scene/scene.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    granlab::dem::load_scene(granlab::fuzz::write_input(data, size, ".toml"));
  } catch (const granlab::InputError&) {
  }
  // The same bytes as overrides, one per line, on the paper's scene.
  std::vector<std::string> sets;
  for (std::size_t a = 0, b; a < text.size(); a = b + 1) {
    b = text.find('\n', a);
    if (b == std::string::npos) b = text.size();
    sets.push_back(text.substr(a, b - a));
  }
  try {
    granlab::dem::load_scene(granlab::data_path("scenes/paper_wave.toml"), sets);
  } catch (const granlab::InputError&) {
  }
  return 0;
}
