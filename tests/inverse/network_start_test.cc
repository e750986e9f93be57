// start = "network_model" (inverse/network_start.h): the study key, and the start it places on
// the quick lattice study, whose answer is known (data/studies/quick_lattice.toml).
#include "inverse/network_start.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "inverse/inverse.h"
#include "inverse/study.h"
#include "tests/calibrate/temp_file.h"

namespace granlab::inverse {
namespace {

using calibrate::testing::input_error_of;
using calibrate::testing::TempFile;

const std::string kData = GRANLAB_STUDY_DATA_DIR;

std::string study(const std::string& head, const std::string& params, const std::string& targets) {
  return "scene = \"" + kData + "/scenes/paper_wave.toml\"\n" + head + "\n" + params + targets;
}
const std::string kModulus = "[[parameter]]\nkey = \"bond.E_Pa\"\nmin = 1e9\nmax = 1e11\nlog = true\n";
const std::string kAlpha = "[[parameter]]\nkey = \"bond.alpha\"\nmin = 0.1\nmax = 1.0\n";
const std::string kNu = "[[parameter]]\nkey = \"bond.nu\"\nmin = 0.0\nmax = 0.45\n";
const std::string kSpeeds =
    "[[target]]\nquantity = \"c_l\"\nconvention = \"paper\"\nvalue = 1480\n"
    "[[target]]\nquantity = \"c_s\"\nconvention = \"paper\"\nvalue = 830\n";

TEST(NetworkStartKey, ParsesAndDefaultsToTheGivenStart) {
  TempFile plain(study("", kModulus + kAlpha, kSpeeds), ".toml");
  EXPECT_FALSE(load_study(plain.path()).network_model_start);
  TempFile f(study("start = \"network_model\"", kModulus + kAlpha, kSpeeds), ".toml");
  EXPECT_TRUE(load_study(f.path()).network_model_start);
}

TEST(NetworkStartKey, RejectsWhatTheModelCannotPlace) {
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases = {
      {study("start = \"model\"", kModulus, kSpeeds), "given | network_model"},
      {study("start = \"network_model\"", kAlpha, kSpeeds), "needs the free parameter bond.E_Pa"},
      {study("start = \"network_model\"", kModulus + kAlpha + kNu, kSpeeds), "at most one other"},
      {study("start = \"network_model\"", kModulus,
             "[[target]]\nquantity = \"c_l\"\nconvention = \"paper\"\nvalue = 1480\n"
             "[[target]]\nquantity = \"c_s\"\nconvention = \"physical\"\nvalue = 830\n"),
       "c_l and c_s, or E and nu"},
      {study("start = \"network_model\"", kModulus, "[[target]]\nquantity = \"n_bonds\"\nvalue = 400\n"),
       "c_l and c_s, or E and nu"},
  };
  for (const auto& c : cases) {
    TempFile f(c.text, ".toml");
    const std::string msg = input_error_of([&] { load_study(f.path()); });
    EXPECT_NE(msg.find("start"), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << msg;
  }
}

// The quick lattice study's answer (SBPLX run to convergence, the study file's comment):
// E_b 12.358 GPa, nu_b 0.19163. From the given start (20 GPa, 0.18) the network model,
// corrected by one wave run there, must place the start within 1 % of E_b and 0.005 of nu_b:
// the lattice's long-wave speeds follow nu_b closely, and E_b scales them exactly.
TEST(NetworkStartPlacement, QuickLatticeStartLandsNearTheKnownAnswer) {
  const Study s = [] {
    Study st = load_study(kData + "/studies/quick_lattice.toml");
    st.network_model_start = true;
    return st;
  }();
  Objective objective(s, wave_lab_model(s));
  const NetworkStart n = place_network_start(objective);
  ASSERT_EQ(n.x.size(), 2u);
  EXPECT_NEAR(n.x[0] / 12.358e9, 1.0, 0.01);
  EXPECT_NEAR(n.x[1], 0.19163, 0.005);
  EXPECT_EQ(objective.calls(), 1);  // one laboratory run, at the given start
  EXPECT_NEAR(n.predicted_cl / n.target_cl, 1.0, 1e-3);
  EXPECT_NEAR(n.predicted_cs / n.target_cs, 1.0, 1e-3);
  EXPECT_NE(n.note.find("bisection"), std::string::npos) << n.note;
}

}  // namespace
}  // namespace granlab::inverse
