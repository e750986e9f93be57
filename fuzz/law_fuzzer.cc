// The law-file reader (core/law.h, read_law and law_from_json under it) on arbitrary bytes:
// every input either loads or ends in InputError. A law it accepts must also survive being
// written and read back (law_to_json, then law_from_json), since calibrate writes what the
// continuum reads: a law the reader accepts but cannot re-read after writing is a finding too.
#include "core/errors.h"
#include "core/law.h"
#include "fuzz/fuzz_input.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  granlab::Law law;
  try {
    law = granlab::read_law(granlab::fuzz::write_input(data, size, ".json"));
  } catch (const granlab::InputError&) {
    return 0;
  }
  try {
    granlab::law_from_json(granlab::law_to_json(law), "(written back)");
  } catch (const granlab::InputError&) {
    std::abort();  // the reader refuses what the writer made of a law the reader accepted
  }
  return 0;
}
