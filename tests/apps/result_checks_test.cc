// Inputs that once gave a wrong answer with exit code 0, or a misleading message: each is now
// refused up front (exit code 2, the file, the key, the value, what is allowed), and a
// command's result is checked before it is reported (docs/cli.md, "Exit codes").
#include "tests/apps/command_test.h"

using granlab::cli_test::CommandTest;

namespace {

using ResultChecks = CommandTest;
using SizeLimits = CommandTest;
using Messages = CommandTest;

const char* kElastic = "c_l_m_s,c_s_m_s,rho_bulk_kg_m3\n";

}  // namespace

// A dynamic path of -5, 0 or NaN steps gave strengths of -6e10 Pa, 0 Pa or null.
TEST_F(ResultChecks, GriffithStepsToBreakOutOfRangeIsBadInput) {
  for (const char* v : {"-5", "0", "nan", "1e20"})
    EXPECT_TRUE(bad_input({"griffith", "--set", "flat", "--cracks", "1:2", "--method", "dynamic", "--steps-to-break", v,
                           "--json"},
                          {"--steps-to-break", "out of range", "10 to 1e9"}));
}

// Fewer than two crack lengths of N >= 6: the slope is null, not 0.
TEST_F(ResultChecks, GriffithSlopeWithoutPointsIsNull) {
  nlohmann::json j;
  ASSERT_TRUE(one_json_object({"griffith", "--set", "flat", "--cracks", "1:2", "--json"}, j));
  const auto& ll = j["fits"]["flat"]["loglog_slope_N_ge_6"];
  EXPECT_EQ(ll["points"], 0);
  EXPECT_TRUE(ll["slope"].is_null());
  for (const auto& p : j["sets"]["flat"]) EXPECT_GT(p["strength_Pa"].get<double>(), 0.0);
}

// Speeds no isotropic solid has (c_s > c_l) wrote a law without E and nu, exit code 0.
TEST_F(ResultChecks, ElasticFitWithoutConstantsWritesNoLaw) {
  const std::string csv = write("e.csv", std::string(kElastic) + "1000,1500,2000\n1010,1490,2000\n");
  EXPECT_TRUE(bad_input({"calibrate", "elastic", csv, "--out", tmp("law.json")},
                        {"e.csv", "does not determine E_Pa, nu", "no law is written", "2/sqrt(3)"}));
  EXPECT_FALSE(std::filesystem::exists(tmp("law.json")));
}

// One row wrote a Griffith law with no quantity at all.
TEST_F(ResultChecks, GriffithFitOfOneRowWritesNoLaw) {
  const std::string csv = write("g.csv", "half_length_m,strength_Pa\n0.001,3e6\n");
  EXPECT_TRUE(bad_input({"calibrate", "griffith", csv, "--width-m", "0.125", "--out", tmp("law.json")},
                        {"g.csv", "does not determine K_Ic_Pa_sqrt_m, a0_m", "rank-deficient"}));
  EXPECT_FALSE(std::filesystem::exists(tmp("law.json")));
}

// A pasted-twice row counted as a second measurement and shrank the standard errors.
TEST_F(ResultChecks, RepeatedCsvRowIsBadInput) {
  const std::string rows = "2922.2,1626.2,1684.8\n2925.7,1650.8,1657.2\n2956.8,1649.5,1645.6\n";
  const std::string csv = write("e.csv", std::string(kElastic) + rows + "2925.7,1650.8,1657.2\n");
  EXPECT_TRUE(bad_input({"calibrate", "elastic", csv, "--json"}, {"e.csv:5", "repeats line 3", "standard errors"}));
  const std::string g = write("g.csv", "half_length_m,strength_Pa\n0.001,3e6\n0.002,2.5e6\n0.001,3e6\n0.004,2e6\n");
  EXPECT_TRUE(bad_input({"calibrate", "griffith", g, "--width-m", "0.125", "--json"}, {"g.csv:4", "repeats line 2"}));
}

// regions = 0 was accepted and ignored; regions = 1000 recorded empty regions as 0 m/s.
TEST_F(ResultChecks, RegionProbeMustHoldParticles) {
  const std::string scene = data("scenes/lattice_wave.toml");
  EXPECT_TRUE(bad_input({"run", scene, "--set", "probes.regions=0", "--plan"},
                        {"probes.regions", "value 0 is out of range", "[1, 1000]"}));
  EXPECT_TRUE(bad_input({"run", scene, "--set", "probes.regions=1000", "--plan"},
                        {"probes.regions", "1000", "without a free particle", "fewer regions"}));
}

// time.duration_s = 1e6 ended in std::bad_alloc after the setup.
TEST_F(SizeLimits, TooManyStepsAreRefusedWithTheEstimate) {
  const std::string scene = data("scenes/lattice_ringing.toml");
  EXPECT_TRUE(bad_input({"run", scene, "--set", "time.steps=0", "--set", "time.duration_s=1e6", "--plan"},
                        {"lattice_ringing.toml", "e+12 steps", "limit: 1e+09 steps", "limits.steps"}));
  // The limit is a scene key: raised, the same run is planned; lowered, a short one is refused.
  nlohmann::json j;
  EXPECT_EQ(granlab({"run", scene, "--set", "limits.steps=1e5", "--plan"}).exit_code, 0);
  EXPECT_TRUE(bad_input({"run", scene, "--set", "limits.steps=1e4", "--plan"}, {"2e+04 steps", "limit: 1e+04"}));
}

// rows = columns = 100000 was accepted and ate memory.
TEST_F(SizeLimits, HugeSampleIsRefusedBeforeItIsBuilt) {
  EXPECT_TRUE(bad_input({"run", data("scenes/lattice_ringing.toml"), "--set", "sample.lattice.rows=100000", "--set",
                         "sample.lattice.columns=100000", "--plan"},
                        {"1e+10 particles", "GiB", "limits.memory_gib"}, 5));
  EXPECT_TRUE(bad_input({"run", data("scenes/lattice_ringing.toml"), "--set", "limits.memory_gib=0.001", "--plan"},
                        {"64 particles", "limit: 1.02 MiB", "limits.memory_gib"}, 5));
}

TEST_F(SizeLimits, ContinuumMeshAndStepsAreHeldToTheLimits) {
  const std::string law = data("continuum/example_law.json"), scene = data("continuum/wave_p.toml");
  EXPECT_TRUE(bad_input({"continuum", law, scene, "--set", "geometry.nx=100000", "--set", "geometry.ny=100000", "--json"},
                        {"wave_p.toml", "1e+10 cells", "limits.memory_gib"}));
  EXPECT_TRUE(bad_input({"continuum", law, scene, "--set", "time.duration_s=1e3", "--json"},
                        {"wave_p.toml", "steps", "limits.steps"}));
}

TEST_F(Messages, DirectoryAsCsvIsNamedAsADirectory) {
  EXPECT_TRUE(bad_input({"calibrate", "elastic", data("calibrate"), "--json"}, {data("calibrate"), "is a directory"}));
}

// A density of 1e-300 kg/m^3 was reported as "no stiffness (no bonds and no contacts)".
TEST_F(Messages, StiffnessOverMassOutOfRangeNamesTheKeys) {
  EXPECT_TRUE(bad_input({"run", data("scenes/lattice_ringing.toml"), "--set", "sample.density_kg_m3=1e-300", "--plan"},
                        {"sample.density_kg_m3", "bond.E_Pa", "range of a double"}));
}

// beta next to alpha failed as "histories have 1 samples".
TEST_F(Messages, BondsNearlyCutThroughNameBetaAndAlpha) {
  EXPECT_TRUE(bad_input({"wave", data("scenes/lattice_p_wave.toml"), "--set", "bond.beta=0.4999", "--json"},
                        {"lattice_p_wave.toml", "8 samples", "at least 16", "bond.beta = 0.4999", "bond.alpha = 0.5"}));
}

TEST_F(Messages, GriffithOptionsAreCheckedBeforeAnySolve) {
  EXPECT_TRUE(bad_input({"griffith", "--geometry", "large", "--large-scale", "8", "--set", "none", "--json"},
                        {"--set 'none'", "flat, irregular, connected, all"}, 5));
  EXPECT_TRUE(bad_input({"griffith", "--law", "fast", "--json"}, {"--law 'fast'", "stress_intensity, energy_release"}));
  EXPECT_TRUE(bad_input({"griffith", "--mII", "nan", "--json"}, {"--mII", "nan", ">= 0"}));
  EXPECT_TRUE(bad_input({"griffith", "--gap", "-1e-4", "--json"}, {"--gap", "-0.0001", "0 < gap < R"}));
}

// One of the six cases' overrides made the scene invalid only after three cases had run.
TEST_F(Messages, Table1ChecksEveryCaseBeforeTheFirst) {
  const std::string scene = write("t.toml", "");
  std::ifstream in(data("scenes/paper_wave.toml"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto at = text.find("alpha = ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find('\n', at) - at, "alpha = 0.09");
  write("t.toml", text);
  EXPECT_TRUE(bad_input({"table1", "--scene", scene, "--out", tmp("out"), "--json"},
                        {"t.toml", "bond.beta", "Table 1's test"}, 10));
  EXPECT_FALSE(std::filesystem::exists(tmp("out/fig2_sample.png")));
}

TEST_F(Messages, OverflowingNumbersAreNotFinite) {
  EXPECT_TRUE(bad_input({"run", data("scenes/lattice_ringing.toml"), "--set", "bond.E_Pa=1e999", "--plan"},
                        {"bond.E_Pa=1e999", "not a finite number"}));
  std::ifstream in(data("continuum/example_law.json"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto at = text.find("\"E_Pa\": ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find(',', at) - at, "\"E_Pa\": 1e999");
  const std::string law = write("law.json", text);
  EXPECT_TRUE(bad_input({"continuum", law, data("continuum/wave_p.toml"), "--json"}, {"law.json", "1e999", "out of range"}));
}

TEST_F(Messages, HexadecimalAndBinaryCsvCellsAreRefused) {
  EXPECT_TRUE(bad_input({"calibrate", "elastic", write("h.csv", std::string(kElastic) + "0x10,1,1\n"), "--json"},
                        {"h.csv:2", "'0x10'", "not a decimal number"}));
  EXPECT_TRUE(bad_input({"calibrate", "elastic", write("b.csv", std::string("c_l_m_s\0\1,c_s\n", 14)), "--json"},
                        {"b.csv:1", "not a text file"}));
}

TEST_F(Messages, SceneWithoutSampleOrBondIsNamed) {
  EXPECT_TRUE(bad_input({"run", write("empty.toml", ""), "--plan"}, {"empty.toml", "'sample'", "[sample] table"}));
  std::ifstream in(data("scenes/lattice_ringing.toml"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto b = text.find("[bond]"), e = text.find("[time]");
  ASSERT_TRUE(b != std::string::npos && e != std::string::npos);
  text.erase(b, e - b);
  EXPECT_TRUE(bad_input({"run", write("nobond.toml", text), "--plan"}, {"nobond.toml", "'bond'", "[bond] table"}));
}

TEST_F(Messages, ContinuumHeightAndOutlineTogetherAreRefused) {
  EXPECT_TRUE(bad_input({"continuum", data("continuum/example_law.json"), data("continuum/wave_s_outline.toml"),
                         "--set", "geometry.height_m=0.03", "--json"},
                        {"geometry.height_m", "top_outline_m", "not both"}));
}

TEST_F(Messages, OptionParserErrorsStartLikeEveryOther) {
  EXPECT_TRUE(bad_input({"compare", "--seeds", "0"}, {"granlab: error: ", "--seeds"}));
}
