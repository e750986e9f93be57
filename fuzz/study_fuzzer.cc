// The inverse study-file reader (inverse/study.h, load_study) on arbitrary bytes: every input
// either loads or ends in InputError, and every parameter of a study it loads starts within
// its bounds. A study names its scene relative to the study file, and the shipped studies say
// "../scenes/paper_wave.toml"; so the input is written as studies/study.toml in a folder of its
// own beside a link scenes -> the shipped data/scenes, and the seeds (copies of
// data/studies/*.toml) reach a real scene unchanged, which lets the fuzzer past the scene check
// into the parameter and target tables.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "core/data_dir.h"
#include "core/errors.h"
#include "fuzz/fuzz_input.h"
#include "inverse/study.h"

namespace {

const std::string& study_path() {
  static const std::string path = [] {
    const std::string dir = granlab::fuzz::scratch_dir() + "/granlab-fuzz-" + std::to_string(::getpid()) + "-study";
    ::mkdir(dir.c_str(), 0700);
    ::mkdir((dir + "/studies").c_str(), 0700);
    ::unlink((dir + "/scenes").c_str());
    ::symlink(granlab::data_path("scenes").c_str(), (dir + "/scenes").c_str());
    return dir + "/studies/study.toml";
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = study_path();
  granlab::fuzz::write_file(path, data, size);
  try {
    const granlab::inverse::Study s = granlab::inverse::load_study(path);
    for (const auto& p : s.parameters)  // a start outside the bounds the reader promised
      if (!(p.start >= p.min && p.start <= p.max)) std::abort();
  } catch (const granlab::InputError&) {
  }
  return 0;
}
