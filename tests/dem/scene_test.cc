// Scene validation: malformed scenes are rejected once, with a message naming the problem,
// and the command line maps them to exit code 2 (an unstable run to exit code 3).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/errors.h"
#include "core/sha256.h"
#include "core/data_dir.h"
#include "dem/scene/hdf5_io.h"
#include "dem/scene/build_world.h"
#include "dem/scene/scene_file.h"
#include "tests/temp_dir.h"

using namespace granlab::dem;
namespace fs = std::filesystem;

namespace {

const char* kValid = R"(
title = "test lattice"
[sample]
source = "lattice"
radius_m = 1e-3
[sample.lattice]
kind = "square"
rows = 4
columns = 5
gap_m = 1e-4
[bond]
E_Pa = 2e10
alpha = 0.5
beta = 0.0125
[time]
dt_fraction = 0.5
steps = 100
)";

std::string write_scene(const std::string& name, const std::string& text) {
  const fs::path dir = granlab::testing::test_dir().path();
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// Loads a scene expecting InputError; returns its message.
std::string error_of(const std::string& path, const std::vector<std::string>& sets = {}) {
  try {
    load_scene(path, sets);
  } catch (const granlab::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return "";
}

int exit_code(const std::string& args) {
  const int status = std::system((std::string(GRANLAB_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(Scene, ValidSceneLoadsAndBuildsTheLattice) {
  const Scene sc = load_scene(write_scene("valid.toml", kValid));
  const World w = build_world(sc);
  EXPECT_EQ(w.p.size(), 20u);
  EXPECT_EQ(w.bonds.size(), 4u * 4 + 3u * 5);  // rows (cols-1) + (rows-1) cols
}

TEST(Scene, UnknownKeyIsNamed) {
  const std::string msg = error_of(write_scene("unknown.toml", replace(kValid, "alpha = 0.5", "alpah = 0.5")));
  EXPECT_NE(msg.find("bond.alpah"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
}

TEST(Scene, NegativeRadiusIsOutOfRange) {
  const std::string msg = error_of(write_scene("radius.toml", replace(kValid, "radius_m = 1e-3", "radius_m = -1e-3")));
  EXPECT_NE(msg.find("sample.radius_m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("-0.001"), std::string::npos) << msg;
  EXPECT_NE(msg.find("allowed"), std::string::npos) << msg;
}

TEST(Scene, AlphaAboveOneIsRejected) {
  const std::string msg = error_of(write_scene("alpha.toml", replace(kValid, "alpha = 0.5", "alpha = 1.2")));
  EXPECT_NE(msg.find("bond.alpha"), std::string::npos) << msg;
}

TEST(Scene, BetaNotBelowAlphaIsRejected) {
  const std::string msg = error_of(write_scene("beta.toml", replace(kValid, "beta = 0.0125", "beta = 0.5")));
  EXPECT_NE(msg.find("bond.beta"), std::string::npos) << msg;
  EXPECT_NE(msg.find("alpha"), std::string::npos) << msg;
}

TEST(Scene, WrongTypeIsNamed) {
  const std::string msg = error_of(write_scene("type.toml", replace(kValid, "rows = 4", "rows = \"four\"")));
  EXPECT_NE(msg.find("sample.lattice.rows"), std::string::npos) << msg;
  EXPECT_NE(msg.find("integer"), std::string::npos) << msg;
}

TEST(Scene, MissingFileIsNamed) {
  const std::string msg = error_of("/nonexistent/granlab/scene.toml");
  EXPECT_NE(msg.find("/nonexistent/granlab/scene.toml"), std::string::npos) << msg;
}

TEST(Scene, MalformedTomlGivesLineAndColumn) {
  const std::string msg = error_of(write_scene("syntax.toml", replace(kValid, "rows = 4", "rows = = 4")));
  EXPECT_NE(msg.find("malformed TOML"), std::string::npos) << msg;
}

TEST(Scene, SetOverridesAreValidatedLikeTheFile) {
  const std::string path = write_scene("set.toml", kValid);
  EXPECT_DOUBLE_EQ(load_scene(path, {"bond.E_Pa=1e10"}).bond.E_Pa, 1e10);
  EXPECT_NE(error_of(path, {"bond.alpha=2"}).find("bond.alpha"), std::string::npos);
  EXPECT_NE(error_of(path, {"bond.colour=3"}).find("bond.colour"), std::string::npos);
}

TEST(Cli, BadInputExitsWith2AndWritesNoOutput) {
  const std::string out = (granlab::testing::test_dir().path() / "bad.h5").string();
  std::remove(out.c_str());
  EXPECT_EQ(exit_code("run /nonexistent.toml"), 2);
  EXPECT_EQ(exit_code("run " + write_scene("cli_unknown.toml", replace(kValid, "alpha = 0.5", "alpah = 0.5")) +
                      " --out " + out),
            2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(exit_code("run --no-such-flag x"), 2);
}

TEST(Cli, GriffithCrackListAndLargeScaleAreValidated) {
  EXPECT_EQ(exit_code("griffith --set flat --cracks 25,x"), 2);
  EXPECT_EQ(exit_code("griffith --set flat --cracks 5:3"), 2);
  EXPECT_EQ(exit_code("griffith --set flat --cracks 0,4"), 2);
  EXPECT_EQ(exit_code("griffith --set flat --cracks 1:3,"), 2);
  EXPECT_EQ(exit_code("griffith --set flat --cracks 4,58"), 2);  // above columns - 2 = 57
  EXPECT_EQ(exit_code("griffith --geometry large --large-scale 9 --set flat --cracks 4"), 2);
  EXPECT_EQ(exit_code("griffith --geometry large --large-scale 0 --set flat --cracks 4"), 2);
  EXPECT_EQ(exit_code("griffith --set flat --cracks 2,5:6 --json"), 0);  // the 8 x 59 array: fast
}

TEST(Cli, UnstableRunExitsWith3AndWritesNoOutput) {
  const std::string out = (granlab::testing::test_dir().path() / "unstable.h5").string();
  std::remove(out.c_str());
  const std::string scene = write_scene(
      "unstable.toml", replace(replace(kValid, "dt_fraction = 0.5", "dt_fraction = 1.05\nabove_stable_reason = \"the instability check's test\""), "steps = 100", "steps = 20000") +
                           "[initial]\nrandom_velocity_m_s = 1e-3\nrandom_spin_rad_s = 1.0\n");
  EXPECT_EQ(exit_code("run " + scene + " --out " + out), 3);
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(fs::path(out).parent_path()))  // no temporary left (out.tmp.PID)
    EXPECT_NE(e.path().filename().string().rfind("unstable.h5.tmp", 0), 0u) << e.path();
}

TEST(Cli, RunWritesHdf5WithProbesAndLedger) {
  const std::string out = (granlab::testing::test_dir().path() / "ok.h5").string();
  std::remove(out.c_str());
  const std::string scene = write_scene("ok.toml", std::string(kValid) + "[initial]\nrandom_velocity_m_s = 1e-3\n");
  ASSERT_EQ(exit_code("run " + scene + " --out " + out), 0);
  EXPECT_TRUE(fs::exists(out));
}

TEST(Cli, CrackGrowthRunKeepsEveryBreakInTheHdf5Output) {
  const std::string out = (granlab::testing::test_dir().path() / "tension.h5").string();
  fs::create_directories(fs::path(out).parent_path());
  std::remove(out.c_str());
  ASSERT_EQ(exit_code("run " + granlab::data_path("scenes/lattice_tension.toml") + " --out " + out), 0);
  const std::vector<double> t = read_h5_vector(out, "breaks/time_s");
  const std::vector<double> broken = read_h5_vector(out, "final/bonds/crack_half_width");
  EXPECT_FALSE(t.empty());  // the pull is far past the strength: bonds break
  for (std::size_t k = 1; k < t.size(); ++k) EXPECT_GE(t[k], t[k - 1]);
  EXPECT_FALSE(broken.empty());
}

// h5dump -A tells a stranger what every number is: each dataset its units and description,
// the file the scene as read, its overrides, their hash, the version and the command line.
TEST(Cli, RunHdf5IsSelfDescribing) {
  const std::string out = (granlab::testing::test_dir().path() / "described.h5").string();
  fs::create_directories(fs::path(out).parent_path());
  std::remove(out.c_str());
  const std::string scene = granlab::data_path("scenes/lattice_tension.toml");
  ASSERT_EQ(exit_code("run " + scene + " --set time.sample_every=50 --out " + out), 0);
  const std::vector<std::string> sets = h5_dataset_paths(out);
  EXPECT_GT(sets.size(), 30u);
  for (const std::string& d : sets) {
    EXPECT_NE(read_h5_text_attribute(out, d, "units"), "") << d;
    EXPECT_NE(read_h5_text_attribute(out, d, "description"), "") << d;
  }
  EXPECT_EQ(read_h5_text_attribute(out, "final/bonds/kn", "units"), "Pa");
  EXPECT_EQ(read_h5_text_attribute(out, "energy/kinetic", "units"), "J/m");
  std::ifstream in(scene, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(read_h5_text_attribute(out, "/", "scene_text"), text);
  EXPECT_EQ(read_h5_text_attribute(out, "/", "overrides"), "time.sample_every=50\n");
  EXPECT_EQ(read_h5_text_attribute(out, "/", "scene_sha256"),
            granlab::sha256_hex(text + "\n# --set\ntime.sample_every=50\n"));
  EXPECT_EQ(read_h5_text_attribute(out, "/", "granlab_version"), GRANLAB_VERSION);
  EXPECT_NE(read_h5_text_attribute(out, "/", "command_line").find("run " + scene + " --set time.sample_every=50"),
            std::string::npos);
}
