// --json prints exactly one JSON object on stdout and nothing else (docs/cli.md), for every
// command that has it, on the cheapest input that runs the command to its end. compare's
// --json is checked by the regression tier (tests/regression), whose driver parses stdout
// as one object: its cheapest run takes about two minutes.
#include "tests/apps/command_test.h"

using granlab::cli_test::CommandTest;

namespace {

using JsonOutput = CommandTest;

// The P-wave lattice cut to 12 x 6 disks and 0.1 ms: the whole wave test in a fraction of a second.
const std::vector<std::string> kSmallWave = {"--set", "sample.lattice.rows=12", "--set", "sample.lattice.columns=6",
                                             "--set", "time.duration_s=1e-4"};

std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST_F(JsonOutput, Run) {
  nlohmann::json j;
  ASSERT_TRUE(one_json_object({"run", data("scenes/lattice_ringing.toml"), "--set", "time.steps=100", "--json"}, j));
  EXPECT_EQ(j["n_particles"], 64);
  EXPECT_EQ(j["steps"], 100);
}

TEST_F(JsonOutput, RunPlanPrintsNothingOnStdout) {
  const granlab::cli_test::Result r = granlab({"run", data("scenes/lattice_ringing.toml"), "--plan", "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST_F(JsonOutput, Wave) {
  nlohmann::json j;
  ASSERT_TRUE(one_json_object(join({"wave", data("scenes/lattice_p_wave.toml"), "--json"}, kSmallWave), j));
  EXPECT_EQ(j["n_particles"], 72);
  EXPECT_GT(j["c_l_m_s"].get<double>(), 0);
}

// Table 1's six cases on a small lattice (the paper's deposit takes seconds).
TEST_F(JsonOutput, Table1) {
  const std::string scene = write("small.toml", R"(
[sample]
source = "lattice"
radius_m = 1e-3
density_kg_m3 = 2650
[sample.lattice]
kind = "square"
rows = 12
columns = 6
gap_m = 1e-4
[bond]
E_Pa = 2e10
nu = 0.18
alpha = 0.5
beta = 0.0125
[time]
dt_fraction = 0.5
duration_s = 1e-4
sample_every = 5
[[group]]
name = "base"
select = "bottom_row"
[[drive]]
group = "base"
velocity_m_s = [0.0, -10.0]
until_s = 4e-6
[probes]
regions = 6
component = "y"
reaction_group = "base"
)");
  nlohmann::json j;
  ASSERT_TRUE(one_json_object({"table1", "--scene", scene, "--json"}, j));
  EXPECT_EQ(j["cases"].size(), 6u);
  EXPECT_EQ(j["scene"], scene);
}

TEST_F(JsonOutput, Griffith) {
  nlohmann::json j;
  ASSERT_TRUE(one_json_object({"griffith", "--set", "flat", "--cracks", "1:3", "--json"}, j));
  EXPECT_EQ(j["geometry"], "paper");
}

TEST_F(JsonOutput, CalibrateEachFitAndMerge) {
  nlohmann::json j;
  for (const char* name : {"elastic", "lattice"}) {
    const std::string fit = name;
    SCOPED_TRACE(fit);
    const std::string csv = data("calibrate/" + fit + "_waves.csv");
    EXPECT_TRUE(one_json_object({"calibrate", fit, csv, "--json", "--out", tmp(fit + ".json")}, j));
  }
  EXPECT_TRUE(one_json_object({"calibrate", "griffith", data("calibrate/griffith_flat.csv"), "--json", "--out",
                               tmp("griffith.json")}, j));
  ASSERT_TRUE(one_json_object({"calibrate", "merge", tmp("elastic.json"), tmp("griffith.json"), "--json"}, j));
  EXPECT_TRUE(j.contains("K_Ic_Pa_sqrt_m")) << j.dump(2);
}

TEST_F(JsonOutput, Inverse) {
  const std::string study = write("study.toml", "scene = \"" + data("scenes/lattice_p_wave.toml") +
                                                    "\"\nmax_evaluations = 2\n"
                                                    "fixed = [\"sample.lattice.rows=12\", \"sample.lattice.columns=6\", "
                                                    "\"time.duration_s=1e-4\"]\n"
                                                    "[[parameter]]\nkey = \"bond.E_Pa\"\nmin = 2e9\nmax = 2e10\n"
                                                    "start = 2e10\nlog = true\n"
                                                    "[[target]]\nquantity = \"c_l\"\nconvention = \"physical\"\n"
                                                    "value = 1480\ntolerance = 0.01\n");
  nlohmann::json j;
  ASSERT_TRUE(one_json_object({"inverse", study, "--log", tmp("study.h5"), "--json"}, j));
  EXPECT_EQ(j["evaluations"], 2);
  EXPECT_TRUE(std::filesystem::exists(tmp("study.h5")));
}

TEST_F(JsonOutput, Continuum) {
  nlohmann::json j;
  ASSERT_TRUE(one_json_object({"continuum", data("continuum/example_law.json"), data("continuum/wave_p.toml"), "--set",
                               "geometry.nx=8", "--set", "geometry.ny=12", "--set", "time.duration_s=20e-6", "--json"},
                              j));
  EXPECT_TRUE(j.contains("c_l_m_s")) << j.dump(2);
}

TEST_F(JsonOutput, Bench) {
  nlohmann::json j;
  ASSERT_TRUE(one_json_object({"bench", "--quick", "--only", "plan", "--json"}, j, 300));
}
