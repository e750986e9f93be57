// The three CSV readers of the calibration on arbitrary bytes: each loads or ends in
// InputError.
#include "calibrate/elastic.h"
#include "calibrate/griffith.h"
#include "calibrate/lattice.h"
#include "core/errors.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = granlab::fuzz::write_input(data, size, ".csv");
  try {
    granlab::calibrate::read_elastic_csv(path);
  } catch (const granlab::InputError&) {
  }
  try {
    granlab::calibrate::read_lattice_csv(path);
  } catch (const granlab::InputError&) {
  }
  try {
    granlab::calibrate::read_griffith_csv(path);
  } catch (const granlab::InputError&) {
  }
  return 0;
}
