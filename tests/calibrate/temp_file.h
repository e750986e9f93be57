// A file in the test's own temporary directory (tests/temp_dir.h), removed when the test ends.
#pragma once
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "tests/temp_dir.h"

namespace granlab::calibrate::testing {

class TempFile {
 public:
  explicit TempFile(const std::string& contents, const std::string& suffix = ".csv") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = granlab::testing::test_dir().file(std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                                              std::to_string(counter_++) + suffix);
    std::ofstream(path_) << contents;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  std::string path_;
};

// Runs `f`, expects an InputError, and returns its message (empty when none was thrown).
template <typename F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const granlab::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError was thrown";
  return "";
}

}  // namespace granlab::calibrate::testing
