// Outputs, command by command (docs/cli.md): checked before any work (an input is never
// overwritten; a path that cannot take the output is refused with exit code 2), and a run
// stopped by SIGINT or SIGTERM leaves no output and no temporary behind.
#include <signal.h>

#include "tests/apps/command_test.h"

using granlab::cli_test::CommandTest;

namespace {

using Outputs = CommandTest;
namespace fs = std::filesystem;

std::string contents(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Nothing named `stem`* is left in the folder (the output or its temporary stem.tmp.PID).
::testing::AssertionResult nothing_named(const fs::path& dir, const std::string& stem) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(stem, 0) == 0)
      return ::testing::AssertionFailure() << e.path() << " is left behind";
  return ::testing::AssertionSuccess();
}

TEST_F(Outputs, AnInputGivenAsTheOutputIsRefusedAndKept) {
  const std::string scene = write("scene.toml", contents(data("scenes/lattice_ringing.toml")));
  EXPECT_TRUE(bad_input({"run", scene, "--out", scene}, {"--out", "is the input"}));
  EXPECT_EQ(contents(scene), contents(data("scenes/lattice_ringing.toml")));
  const std::string csv = write("e.csv", contents(data("calibrate/elastic_waves.csv")));
  EXPECT_TRUE(bad_input({"calibrate", "elastic", csv, "--out", csv}, {"--out", "is the input"}));
  EXPECT_EQ(contents(csv), contents(data("calibrate/elastic_waves.csv")));
  const std::string law = write("law.json", contents(data("continuum/example_law.json")));
  EXPECT_TRUE(bad_input({"calibrate", "merge", law, data("continuum/example_law.json"), "--out", law}, {"is the input"}));
}

TEST_F(Outputs, PlacesThatCannotTakeTheOutputAreRefusedBeforeTheRun) {
  const std::string scene = data("scenes/lattice_ringing.toml");
  EXPECT_TRUE(bad_input({"run", scene, "--out", "/proc/x.h5"}, {"--out", "/proc/x.h5", "not writable"}));
  const std::string file = write("a_file", "");
  EXPECT_TRUE(bad_input({"run", scene, "--out", file + "/x.h5"}, {"--out", "is not a folder"}));
  EXPECT_TRUE(bad_input({"run", scene, "--out", tmp("")}, {"--out", "is a directory"}));
  EXPECT_TRUE(bad_input({"wave", data("scenes/lattice_p_wave.toml"), "--out", file}, {"--out", "is not a folder"}));
  EXPECT_TRUE(bad_input({"demo", "--out", file}, {"--out", "a_file", "is not a folder"}));
  EXPECT_TRUE(bad_input({"compare", "--out", file, "--json"}, {"--out", "is not a folder"}));
  EXPECT_TRUE(bad_input({"griffith", "--plot", file + "/fig6.png"}, {"--plot", "is not a folder"}));
}

TEST_F(Outputs, AnInterruptedRunStopsCleanlyWithItsExitCode) {
  const std::string scene = data("scenes/lattice_ringing.toml");
  for (const auto& [sig, code] : {std::pair{SIGINT, 130}, std::pair{SIGTERM, 143}}) {
    const std::string out = tmp("run.h5");
    // 1e8 steps of the 8 x 8 lattice: minutes, stopped after one second.
    EXPECT_EQ(granlab::cli_test::interrupted_run(GRANLAB_BINARY, {"run", scene, "--set", "time.steps=100000000", "--out", out}, sig, 1.0),
              code);
    EXPECT_TRUE(nothing_named(dir_, "run.h5"));
  }
}

}  // namespace
