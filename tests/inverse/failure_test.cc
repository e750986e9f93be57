// Failed evaluations (inverse/packings.h): a packing that throws fails its evaluation, which
// is recorded with its reason, logged, replayed on resume, and penalised; the study goes on.
#include <atomic>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "inverse/inverse.h"
#include "inverse/inverse_log.h"
#include "inverse/packings.h"
#include "inverse/study.h"
#include "tests/calibrate/temp_file.h"
#include "tests/temp_dir.h"

namespace granlab::inverse {
namespace {

using calibrate::testing::TempFile;

const std::string kScene = std::string(GRANLAB_STUDY_DATA_DIR) + "/scenes/paper_wave.toml";

// c_l = 1000 sqrt(E_b / 10 GPa): the target 1480 m/s sits at E_b = 21.9 GPa. Seed 2 of any
// E_b above 50 GPa goes unstable. The start, 60 GPa, is in that region; the first step (0.3 of
// the unit box) leaves it.
std::string study_text() {
  return "scene = \"" + kScene + "\"\npackings = 3\nstop_when_reached = false\nmax_evaluations = 40\ninitial_step = 0.3\n"
         "[[parameter]]\nkey = \"bond.E_Pa\"\nmin = 1e9\nmax = 1e11\nstart = 6e10\nlog = true\n"
         "[[target]]\nquantity = \"c_l\"\nconvention = \"paper\"\nvalue = 1480\ntolerance = 1e-3\n";
}

PackingModel unstable_above_50_GPa(std::atomic<int>* calls) {
  return [calls](const std::vector<double>& x, int seed) {
    ++*calls;
    if (x[0] > 5e10 && seed == 2) throw UnstableError("the energy ran away at step 7");
    Outputs y{};
    y[kClPaper] = 1000 * std::sqrt(x[0] / 1e10);
    y[kRhoBulk] = 1;
    return y;
  };
}

TEST(FailedEvaluation, IsRecordedPenalisedLoggedAndReplayed) {
  TempFile f(study_text(), ".toml");
  const Study s = load_study(f.path());
  const std::string log = granlab::testing::test_dir().file("failed.h5");
  std::atomic<int> calls{0};
  {
    Objective objective(s, unstable_above_50_GPa(&calls), log);
    EXPECT_LT(objective({2e10}), 1);
    EXPECT_EQ(objective({6e10}), kFailedObjective);
    const Evaluation& e = objective.evaluations().back();
    EXPECT_TRUE(e.failed);
    EXPECT_EQ(e.failure, "seed 2: unstable: the energy ran away at step 7");
    EXPECT_TRUE(std::isnan(e.y[kClPaper]));
    EXPECT_FALSE(objective.evaluations().front().failed);
  }
  EXPECT_EQ(calls, 6);  // every packing of both points ran: the failure did not stop seed 3
  const InverseLog read = read_inverse_log(log);
  ASSERT_EQ(read.evaluations.size(), 2u);
  EXPECT_FALSE(read.evaluations[0].failed);
  EXPECT_TRUE(read.evaluations[1].failed);
  EXPECT_EQ(read.evaluations[1].failure, "seed 2: unstable: the energy ran away at step 7");
  // Resumed: the failure comes from the log, not from a rerun.
  Objective resumed(s, unstable_above_50_GPa(&calls), log);
  EXPECT_EQ(resumed({6e10}), kFailedObjective);
  EXPECT_EQ(resumed.cache_hits(), 1);
  EXPECT_EQ(calls, 6);
  std::filesystem::remove(log);
}

TEST(FailedEvaluation, StudyStartingInAFailingRegionGoesOnAndCountsThem) {
  TempFile f(study_text(), ".toml");
  const Study s = load_study(f.path());
  std::atomic<int> calls{0};
  Objective objective(s, unstable_above_50_GPa(&calls));
  const StudyResult r = run_study(objective);
  EXPECT_GE(r.failed, 1);
  EXPECT_FALSE(r.best.failed);
  EXPECT_NEAR(r.best.x[0], 1.48 * 1.48 * 1e10, 1e-3 * 2.19e10);
}

}  // namespace
}  // namespace granlab::inverse
