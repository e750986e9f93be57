// The regression tier's one driver (tests/README.md): runs the granlab command that a
// reference file names and compares its JSON output with the output stored there, number by
// number within the file's relative tolerance. With GRANLAB_REGENERATE=1 it stores the output
// instead (through a temporary file and a rename).
//   test_regression REFERENCE.json [gtest flags]
// A reference file is one JSON object:
//   command    the arguments after `granlab`; <data> is the data folder, <tmp> a fresh folder
//              (also the working directory)
//   tolerance  {"relative": r, "why": "..."}: |now - reference| <= r |reference| per number
//   check      JSON pointers to compare, or ["all"]
//   skip_keys  regex of object keys left out on both sides (wall times, dates)
//   reference  the stored output, with the data folder and <tmp> written as placeholders
// Environment: GRANLAB_REGRESSION_BINARY runs another build's granlab (to generate the
// references with the build before a refactoring); GRANLAB_DATA_DIR the data folder.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/data_dir.h"
#include "tests/apps/run_granlab.h"
#include "tests/regression/json_compare.h"

namespace fs = std::filesystem;
using granlab::regression::Json;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The longest case (compare --no-griffith) takes about 2 minutes on 2 idle cores and up to
// 10 on a loaded machine; the limit stops a hung run before CTest's TIMEOUT (2400 s), so the
// message says which command hung and the run is ended with it.
constexpr double kLimitS = 1800;

std::string binary() {
  const char* env = std::getenv("GRANLAB_REGRESSION_BINARY");
  return env && *env ? env : GRANLAB_BINARY;
}

bool regenerating() {
  const char* env = std::getenv("GRANLAB_REGENERATE");
  return env && std::string(env) == "1";
}

// The command's words with <data> and <tmp> filled in.
std::vector<std::string> arguments(const std::string& command, const fs::path& work) {
  std::vector<std::string> args;
  std::istringstream words(command);
  for (std::string w; words >> w;) {
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"<data>", granlab::data_dir()},
                                   {"<tmp>", work.string()}})
      for (auto at = w.find(from); at != std::string::npos; at = w.find(from)) w.replace(at, from.size(), to);
    args.push_back(w);
  }
  return args;
}

std::string tail(const std::string& s, std::size_t n = 2000) { return s.size() > n ? "..." + s.substr(s.size() - n) : s; }

// Writes the file through a temporary one and a rename, so no half-written reference is left.
void write_reference(const fs::path& file, const Json& j) {
  const fs::path tmp = file.string() + ".tmp";
  std::ofstream(tmp) << j.dump(2) << "\n";
  fs::rename(tmp, file);
}

class ReferenceTest : public testing::Test {
 public:
  explicit ReferenceTest(fs::path file) : file_(std::move(file)) {}

  void TestBody() override {
    ASSERT_TRUE(fs::is_regular_file(file_))
        << file_ << ": no reference file; write one (command, tolerance, check, skip_keys) like the others in "
        << file_.parent_path() << " and run GRANLAB_REGENERATE=1 ctest -L regression";
    Json spec;
    ASSERT_NO_THROW(spec = Json::parse(read_text(file_))) << file_ << ": not valid JSON";
    const std::string command = spec.at("command").get<std::string>();
    const std::regex skip(spec.value("skip_keys", std::string("$^")));
    const fs::path dir = fs::temp_directory_path() /
                         ("granlab_regression_" + file_.stem().string() + "_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "tmp");

    const granlab::cli_test::Result r = granlab::cli_test::run(binary(), arguments(command, dir / "tmp"), dir / "tmp", kLimitS);
    ASSERT_FALSE(r.timed_out) << "granlab " << command << ": stopped after " << kLimitS << " s\n" << tail(r.err);
    ASSERT_EQ(r.exit_code, 0) << "granlab " << command << "\n" << tail(r.err);
    Json output;
    ASSERT_NO_THROW(output = Json::parse(r.out)) << "granlab " << command << ": stdout is not one JSON object\n"
                                                 << tail(r.out);
    ASSERT_TRUE(output.is_object()) << "granlab " << command << ": stdout is JSON but not an object";
    const Json now = granlab::regression::normalise(
        output, {{(dir / "tmp").string(), "<tmp>"}, {granlab::data_dir(), "<data>"}}, skip);

    if (regenerating()) {
      spec["reference"] = now;
      write_reference(file_, spec);
      std::cout << "regenerated " << file_.string() << " with " << binary() << "\n";
    } else {
      check(spec, now, command, skip);
    }
    if (!HasFailure()) fs::remove_all(dir);
    else std::cout << "outputs kept in " << dir << "\n";
  }

 private:
  void check(const Json& spec, const Json& now, const std::string& command, const std::regex& skip) {
    ASSERT_TRUE(spec.contains("reference")) << file_ << ": no stored output; run GRANLAB_REGENERATE=1";
    granlab::regression::CompareOptions o;
    o.relative = spec.at("tolerance").at("relative").get<double>();
    o.skip = skip;
    std::vector<granlab::regression::Difference> diffs;
    for (const Json& where : spec.at("check")) {
      const std::string w = where.get<std::string>();
      for (auto& d : granlab::regression::compare(spec["reference"], now, w == "all" ? "" : w, o))
        diffs.push_back(std::move(d));
    }
    std::ostringstream s;
    for (std::size_t i = 0; i < diffs.size() && i < 40; ++i)
      s << "  " << (diffs[i].where.empty() ? "/" : diffs[i].where) << ": " << diffs[i].what << "\n";
    if (diffs.size() > 40) s << "  ... " << diffs.size() - 40 << " more\n";
    char tolerance[32];
    std::snprintf(tolerance, sizeof tolerance, "%g", o.relative);
    EXPECT_TRUE(diffs.empty()) << "granlab " << command << ": " << diffs.size() << " differences from " << file_
                               << " (relative tolerance " << tolerance << "):\n"
                               << s.str() << "if the change is intended: GRANLAB_REGENERATE=1 ctest -L regression -R "
                               << file_.stem().string();
  }

  fs::path file_;
};

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  if (argc != 2) {
    std::cerr << "usage: test_regression REFERENCE.json [gtest flags]\n";
    return 2;
  }
  const fs::path file = fs::absolute(argv[1]);
  testing::RegisterTest("Regression", file.stem().string().c_str(), nullptr, nullptr, __FILE__, __LINE__,
                        [file]() -> testing::Test* { return new ReferenceTest(file); });
  return RUN_ALL_TESTS();
}
