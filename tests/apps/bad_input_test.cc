// Bad input, command by command: exit code 2, nothing on stdout, and a message naming the
// file, the key or the value (docs/cli.md). Each input fails before any simulation runs.
#include "tests/apps/command_test.h"

using granlab::cli_test::CommandTest;

namespace {

using RunCommand = CommandTest;
using WaveCommand = CommandTest;
using Table1Command = CommandTest;
using GriffithCommand = CommandTest;
using CalibrateCommand = CommandTest;
using InverseCommand = CommandTest;
using ContinuumCommand = CommandTest;
using CompareCommand = CommandTest;
using DemoCommand = CommandTest;
using BenchCommand = CommandTest;

const char* kStudy = R"(scene = "%s"
max_evaluations = 2
[[parameter]]
key = "bond.E_Pa"
min = 2e9
max = 2e10
start = 2e10
[[target]]
quantity = "c_l"
convention = "physical"
value = 1480
tolerance = 0.01
)";

std::string study(const std::string& scene, const std::string& extra = "") {
  char text[512];
  std::snprintf(text, sizeof text, kStudy, scene.c_str());
  return text + extra;
}

}  // namespace

TEST_F(RunCommand, MissingSceneIsNamed) {
  EXPECT_TRUE(bad_input({"run", tmp("missing.toml"), "--json"}, {tmp("missing.toml"), "cannot open"}));
}

TEST_F(RunCommand, DirectoryAsSceneIsNamed) {
  EXPECT_TRUE(bad_input({"run", data("scenes"), "--json"}, {data("scenes"), "is a directory"}));
}

TEST_F(RunCommand, UnknownKeyViaSetIsNamedWithTheAllowedOnes) {
  EXPECT_TRUE(bad_input({"run", data("scenes/lattice_ringing.toml"), "--set", "bond.nosuch=1", "--json"},
                        {"lattice_ringing.toml", "unknown key 'bond.nosuch'", "allowed", "E_Pa"}));
}

TEST_F(RunCommand, OutOfRangeValueIsNamedWithTheRange) {
  EXPECT_TRUE(bad_input({"run", data("scenes/lattice_ringing.toml"), "--set", "time.dt_fraction=-1", "--json"},
                        {"time.dt_fraction", "-1", "out of range", "(0, 10]"}));
  EXPECT_TRUE(bad_input({"run", data("scenes/lattice_ringing.toml"), "--set", "bond.nu=0.7", "--plan"},
                        {"bond.nu", "0.7", "(-1, 0.5)"}));
}

TEST_F(WaveCommand, MissingAndDirectorySceneAreNamed) {
  EXPECT_TRUE(bad_input({"wave", tmp("missing.toml"), "--json"}, {tmp("missing.toml"), "cannot open"}));
  EXPECT_TRUE(bad_input({"wave", data("scenes"), "--json"}, {data("scenes"), "is a directory"}));
}

TEST_F(WaveCommand, UnknownKeyViaSetIsNamed) {
  EXPECT_TRUE(bad_input({"wave", data("scenes/lattice_p_wave.toml"), "--set", "sample.lattice.rowz=3", "--json"},
                        {"unknown key 'sample.lattice.rowz'", "rows"}));
}

// A scene without a driven base is a valid scene but not a wave test.
TEST_F(WaveCommand, SceneWithoutADriveIsNotAWaveTest) {
  EXPECT_TRUE(bad_input({"wave", data("scenes/lattice_ringing.toml"), "--json"}, {"lattice_ringing.toml", "[[drive]]"}));
  EXPECT_TRUE(bad_input({"wave", data("scenes/lattice_tension.toml"), "--json"}, {"drive[0].until_s", "until_s > 0"}));
}

TEST_F(Table1Command, MissingAndDirectorySceneAreNamed) {
  EXPECT_TRUE(bad_input({"table1", "--scene", tmp("missing.toml"), "--json"}, {tmp("missing.toml"), "cannot open"}));
  EXPECT_TRUE(bad_input({"table1", "--scene", data("scenes"), "--json"}, {data("scenes"), "is a directory"}));
}

TEST_F(GriffithCommand, UnknownGeometryAndMethodNameTheAllowedOnes) {
  EXPECT_TRUE(bad_input({"griffith", "--geometry", "huge", "--json"}, {"--geometry 'huge'", "paper, large"}));
  EXPECT_TRUE(bad_input({"griffith", "--method", "fast", "--json"}, {"--method 'fast'", "static, dynamic"}));
}

TEST_F(GriffithCommand, OutOfRangeCracksAndScaleAreNamed) {
  EXPECT_TRUE(bad_input({"griffith", "--cracks", "0:3", "--json"}, {"--cracks '0:3'", "1 <= A <= B <= 57"}));
  EXPECT_TRUE(bad_input({"griffith", "--large-scale", "9", "--json"}, {"--large-scale", "9", "1 to 8"}));
}

TEST_F(CalibrateCommand, MissingAndDirectoryCsvAreNamed) {
  EXPECT_TRUE(bad_input({"calibrate", "elastic", tmp("missing.csv"), "--json"}, {tmp("missing.csv"), "cannot open"}));
  EXPECT_TRUE(bad_input({"calibrate", "lattice", data("calibrate"), "--json"}, {data("calibrate")}));
}

TEST_F(CalibrateCommand, OutOfRangeOptionsAreNamed) {
  EXPECT_TRUE(bad_input({"calibrate", "griffith", data("calibrate/griffith_flat.csv"), "--loss", "nosuch"},
                        {"--loss", "nosuch", "none,huber,cauchy"}));
  EXPECT_TRUE(bad_input({"calibrate", "griffith", data("calibrate/griffith_flat.csv"), "--regime-tolerance", "2"},
                        {"--regime-tolerance", "2"}));
  EXPECT_TRUE(bad_input({"calibrate", "merge", data("continuum/example_law.json")}, {"LAWS", "At least 2"}));
}

TEST_F(CalibrateCommand, OutputInAMissingDirectoryIsNamed) {
  EXPECT_TRUE(bad_input({"calibrate", "elastic", data("calibrate/elastic_waves.csv"), "--out", tmp("no/law.json")},
                        {"--out", tmp("no"), "does not exist"}));
  EXPECT_FALSE(std::filesystem::exists(tmp("no")));
}

TEST_F(InverseCommand, MissingAndDirectoryStudyAreNamed) {
  EXPECT_TRUE(bad_input({"inverse", tmp("missing.toml"), "--json"}, {tmp("missing.toml"), "cannot open the study file"}));
  EXPECT_TRUE(bad_input({"inverse", data("studies"), "--json"}, {data("studies"), "is a directory"}));
}

TEST_F(InverseCommand, UnknownKeyInTheStudyIsNamed) {
  const std::string f = write("study.toml", study(data("scenes/lattice_p_wave.toml"), "max_evaluationz = 3\n"));
  EXPECT_TRUE(bad_input({"inverse", f, "--log", tmp("log.h5"), "--json"}, {"study.toml", "max_evaluationz"}));
  EXPECT_FALSE(std::filesystem::exists(tmp("log.h5")));
}

TEST_F(InverseCommand, MissingSceneOfTheStudyIsNamed) {
  const std::string f = write("study.toml", study(tmp("missing.toml")));
  EXPECT_TRUE(bad_input({"inverse", f, "--log", tmp("log.h5"), "--json"}, {tmp("missing.toml")}));
}

TEST_F(ContinuumCommand, MissingAndDirectoryLawAreNamed) {
  EXPECT_TRUE(bad_input({"continuum", tmp("missing.json"), data("continuum/wave_p.toml"), "--json"},
                        {"LAW", tmp("missing.json"), "does not exist"}));
  EXPECT_TRUE(bad_input({"continuum", data("continuum"), data("continuum/wave_p.toml"), "--json"},
                        {"LAW", data("continuum"), "directory"}));
}

TEST_F(ContinuumCommand, UnknownKeyAndOutOfRangeValueViaSetAreNamed) {
  const std::string law = data("continuum/example_law.json"), scene = data("continuum/wave_p.toml");
  EXPECT_TRUE(bad_input({"continuum", law, scene, "--set", "mesh.nx=3", "--json"}, {"wave_p.toml", "'mesh'", "geometry"}));
  EXPECT_TRUE(bad_input({"continuum", law, scene, "--set", "geometry.nx=-3", "--json"},
                        {"geometry.nx", "-3", "out of range"}));
}

TEST_F(CompareCommand, OutOfRangeOptionsAreNamed) {
  EXPECT_TRUE(bad_input({"compare", "--seeds", "0", "--json"}, {"--seeds", "0", "1 to 20"}));
  EXPECT_TRUE(bad_input({"compare", "--paper-max-crack", "99", "--json"}, {"--paper-max-crack", "99", "1 to 57"}));
  EXPECT_TRUE(bad_input({"compare", "--large-cracks", "1,2", "--json", "--out", tmp("out")},
                        {"--large-cracks '1,2'", "at least 3"}));
}

TEST_F(DemoCommand, OutThatIsAFileIsBadInputNamingIt) {
  const std::string file = write("a_file", "");
  EXPECT_TRUE(bad_input({"demo", "--out", file}, {"a_file", "is not a folder"}));
}

TEST_F(BenchCommand, UnknownPartIsNamedWithTheAllowedOnes) {
  EXPECT_TRUE(bad_input({"bench", "--only", "nosuch", "--json"}, {"--only", "nosuch", "kernel,setup,plan,tradeoffs,continuum"}));
}
