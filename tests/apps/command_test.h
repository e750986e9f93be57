// What the command-level tests share: a fresh working folder per test, the granlab of this
// build, and the two contracts of docs/cli.md they check again and again (bad input: exit
// code 2, nothing on stdout, a message naming it; --json: exactly one JSON object on stdout).
#pragma once
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/data_dir.h"
#include "tests/apps/run_granlab.h"

namespace granlab::cli_test {

class CommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("granlab_apps_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(dir_);
  }

  // granlab ARGS from the test's folder; the limit stops a command that would run far longer
  // than its cheap input should take.
  Result granlab(const std::vector<std::string>& args, double limit_s = 120) const {
    return run(GRANLAB_BINARY, args, dir_, limit_s);
  }

  // A path in the test's folder, and a file written there.
  std::string tmp(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return tmp(name);
  }

  static std::string data(const std::string& rel) { return data_path(rel); }

  // Exit code 2, nothing on stdout, and every one of `named` in the message on stderr; within
  // `limit_s` where the input must be refused before any work.
  ::testing::AssertionResult bad_input(const std::vector<std::string>& args, const std::vector<std::string>& named,
                                       double limit_s = 120) const {
    const Result r = granlab(args, limit_s);
    if (r.exit_code != 2)
      return ::testing::AssertionFailure() << command_line(args) << ": exit code " << r.exit_code
                                           << (r.timed_out ? " (timed out)" : "") << ", 2 expected; stderr:\n" << r.err;
    if (!r.out.empty()) return ::testing::AssertionFailure() << command_line(args) << ": stdout not empty:\n" << r.out;
    for (const std::string& n : named)
      if (r.err.find(n) == std::string::npos)
        return ::testing::AssertionFailure() << command_line(args) << ": the message does not name '" << n << "':\n"
                                             << r.err;
    return ::testing::AssertionSuccess();
  }

  // Exit code 0 and stdout exactly one JSON object (only whitespace after it), kept in `json`.
  ::testing::AssertionResult one_json_object(const std::vector<std::string>& args, nlohmann::json& json,
                                             double limit_s = 120) const {
    const Result r = granlab(args, limit_s);
    if (r.exit_code != 0)
      return ::testing::AssertionFailure() << command_line(args) << ": exit code " << r.exit_code
                                           << (r.timed_out ? " (timed out)" : "") << "; stderr:\n" << r.err;
    try {
      json = nlohmann::json::parse(r.out);
    } catch (const nlohmann::json::parse_error& e) {
      return ::testing::AssertionFailure() << command_line(args) << ": stdout is not one JSON object (" << e.what()
                                           << "):\n" << r.out.substr(0, 2000);
    }
    if (!json.is_object()) return ::testing::AssertionFailure() << command_line(args) << ": stdout is JSON but not an object";
    return ::testing::AssertionSuccess();
  }

  std::filesystem::path dir_;
};

}  // namespace granlab::cli_test
