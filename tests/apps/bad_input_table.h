// The bad-input table's row and its check, shared by the two files of rows
// (bad_input_table_test.cc: scenes, Griffith sweeps and studies; bad_input_table_fits_test.cc:
// CSVs, law files, continuum scenes and the pipeline commands).
//
// A row is one command that must be refused up front (docs/cli.md): exit code 2 within a few
// seconds, nothing on stdout, every named substring in the message on stderr, and nothing
// written: the named outputs do not exist and the working folder holds only the row's inputs.
// In arguments, file texts and named substrings, <data> stands for the shipped data folder and
// <tmp> for the row's working folder (also the command's working directory, so a bare file
// name is a file there).
#pragma once
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "tests/apps/command_test.h"

namespace granlab::cli_test {

// A file the row writes into its folder first: a shipped file (`from`, relative to data/)
// with `edits` (each replaces the first occurrence of its first string; an empty first string
// prepends) and then, when `cut_after` is set, truncated just after its first occurrence; or,
// without `from`, `text` as it stands (bytes included).
struct Input {
  std::string name, from;
  std::vector<std::pair<std::string, std::string>> edits;
  std::string cut_after, text;
};

inline Input text(std::string name, std::string t) { return {std::move(name), "", {}, "", std::move(t)}; }
inline Input edit(std::string name, std::string from, std::vector<std::pair<std::string, std::string>> e) {
  return {std::move(name), std::move(from), std::move(e), "", ""};
}
inline Input cut(std::string name, std::string from, std::string after) {
  return {std::move(name), std::move(from), {}, std::move(after), ""};
}

struct BadInputCase {
  std::string name;                 // the test's name: letters, digits and underscores
  std::vector<std::string> args;    // after `granlab`
  std::vector<Input> inputs;        // written first
  std::vector<std::string> named;   // each must appear in the message
  std::vector<std::string> absent;  // outputs that must not exist afterwards
  std::string env = "";             // NAME=value set for the run, or empty
};

// A row prints as its name (in failures and in the test list).
inline void PrintTo(const BadInputCase& c, std::ostream* os) { *os << c.name; }
inline std::string case_name(const ::testing::TestParamInfo<BadInputCase>& info) { return info.param.name; }

class BadInputTable : public CommandTest, public ::testing::WithParamInterface<BadInputCase> {
 protected:
  // Every row is refused before any work: a run this long has started simulating.
  static constexpr double kLimit_s = 5;

  // CommandTest names the folder after the test, whose parameterised name holds '/'.
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("granlab_bad_input_table_" + GetParam().name + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }

  std::string expand(std::string s) const {
    for (const auto& [tag, value] : {std::pair<std::string, std::string>{"<data>", data_dir()}, {"<tmp>", dir_.string()}})
      for (auto at = s.find(tag); at != std::string::npos; at = s.find(tag, at + value.size()))
        s.replace(at, tag.size(), value);
    return s;
  }

  ::testing::AssertionResult write_input(const Input& in) const {
    std::string t = in.text;
    if (!in.from.empty()) {
      std::ifstream f(data(in.from), std::ios::binary);
      if (!f) return ::testing::AssertionFailure() << "cannot read the shipped file " << data(in.from);
      t.assign(std::istreambuf_iterator<char>(f), {});
    }
    for (const auto& [find, with] : in.edits) {
      const auto at = find.empty() ? 0 : t.find(find);
      if (at == std::string::npos)
        return ::testing::AssertionFailure() << in.from << " no longer holds '" << find << "'; update the row";
      t.replace(at, find.size(), with);
    }
    if (!in.cut_after.empty()) {
      const auto at = t.find(in.cut_after);
      if (at == std::string::npos)
        return ::testing::AssertionFailure() << in.from << " no longer holds '" << in.cut_after << "'; update the row";
      t.resize(at + in.cut_after.size());
    }
    std::ofstream(dir_ / in.name, std::ios::binary) << expand(t);
    return ::testing::AssertionSuccess();
  }

  // The row's verdict: one failure message listing everything that went wrong.
  ::testing::AssertionResult refused(const BadInputCase& c) const {
    std::vector<std::string> args;
    for (const auto& a : c.args) args.push_back(expand(a));
    const std::string env = expand(c.env), env_name = env.substr(0, env.find('='));
    if (!env.empty()) setenv(env_name.c_str(), env.substr(env.find('=') + 1).c_str(), 1);
    const Result r = granlab(args, kLimit_s);
    if (!env.empty()) unsetenv(env_name.c_str());

    std::string wrong;
    if (r.timed_out) wrong += "  still running after " + std::to_string(int(kLimit_s)) + " s (killed)\n";
    else if (r.exit_code != 2) wrong += "  exit code " + std::to_string(r.exit_code) + ", 2 expected\n";
    if (!r.out.empty()) wrong += "  stdout not empty: " + r.out.substr(0, 300) + "\n";
    for (const auto& n : c.named)
      if (r.err.find(expand(n)) == std::string::npos) wrong += "  the message does not name '" + expand(n) + "'\n";
    for (const auto& a : c.absent)
      if (std::filesystem::exists(dir_ / expand(a))) wrong += "  '" + expand(a) + "' was written\n";
    for (const auto& e : std::filesystem::directory_iterator(dir_)) {
      const std::string f = e.path().filename().string();
      bool input = false;
      for (const auto& in : c.inputs) input = input || in.name == f;
      if (!input) wrong += "  '" + f + "' appeared in the working folder\n";
    }
    if (wrong.empty()) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << (env.empty() ? "" : env + " ") << command_line(args) << ":\n"
                                         << wrong << "stderr:\n" << r.err;
  }
};

}  // namespace granlab::cli_test
