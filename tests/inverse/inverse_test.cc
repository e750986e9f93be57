// Inverse studies: the study parser, the optimiser on a surrogate with a known minimum,
// the cache, resuming from the HDF5 log, and one tiny study through the DEM.
#include "inverse/inverse.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

#include "inverse/inverse_log.h"
#include "inverse/study.h"
#include "tests/calibrate/temp_file.h"
#include "tests/temp_dir.h"

namespace granlab::inverse {
namespace {

using calibrate::testing::input_error_of;
using calibrate::testing::TempFile;

const std::string kScene = std::string(GRANLAB_STUDY_DATA_DIR) + "/scenes/paper_wave.toml";

std::string study_text(const std::string& head, const std::string& tail = "") {
  return "scene = \"" + kScene + "\"\n" + head +
         "\n[[parameter]]\nkey = \"bond.E_Pa\"\nmin = 1e9\nmax = 1e11\nlog = true\n"
         "[[parameter]]\nkey = \"bond.alpha\"\nmin = 0.1\nmax = 1.0\n"
         "[[target]]\nquantity = \"c_l\"\nconvention = \"paper\"\nvalue = 1480\ntolerance = 1e-4\n"
         "[[target]]\nquantity = \"c_s\"\nconvention = \"paper\"\nvalue = 830\ntolerance = 1e-4\n" +
         tail;
}

// A surrogate with a known answer: c_l = 1000 sqrt(E_b / 10 GPa), c_s = 1200 alpha, so the
// targets sit at E_b = 1.48^2 x 10 GPa and alpha = 830 / 1200.
Outputs surrogate(const std::vector<double>& x) {
  Outputs y{};
  y[kClPaper] = 1000 * std::sqrt(x[0] / 1e10);
  y[kCsPaper] = 1200 * x[1];
  y[kRhoBulk] = 1;
  return y;
}
constexpr double kEAnswer = 1.48 * 1.48 * 1e10, kAlphaAnswer = 830.0 / 1200.0;

std::string temp_log(const std::string& name) {
  const std::string p = granlab::testing::test_dir().file(name + ".h5");
  std::filesystem::remove(p);
  return p;
}

TEST(StudyParser, ReadsAValidStudyAndTheShippedOnes) {
  TempFile f(study_text("algorithm = \"COBYLA\"\nmax_evaluations = 50\npackings = 2\nfixed = [\"bond.nu=0.2\"]"),
             ".toml");
  const Study s = load_study(f.path());
  EXPECT_EQ(s.algorithm, Algorithm::kCobyla);
  EXPECT_EQ(s.max_evaluations, 50);
  EXPECT_EQ(s.packings, 2);
  ASSERT_EQ(s.parameters.size(), 2u);
  EXPECT_TRUE(s.parameters[0].log);
  EXPECT_NEAR(s.parameters[0].start, 1e10, 1e-3);  // geometric midpoint
  EXPECT_NEAR(s.parameters[1].start, 0.55, 1e-12);
  EXPECT_NEAR(s.parameters[0].to_value(s.parameters[0].to_unit(3e9)), 3e9, 1e-3);
  EXPECT_EQ(load_study(f.path()).algorithm, Algorithm::kCobyla);
  for (const char* shipped : {"/studies/paper_table1.toml", "/studies/target_rock.toml"})
    EXPECT_NO_THROW(load_study(std::string(GRANLAB_STUDY_DATA_DIR) + shipped)) << shipped;
}

TEST(StudyParser, DefaultStartOfALogParameterIsWithinItsBounds) {
  // sqrt(min * max) underflows to 0 here.
  TempFile f("scene = \"" + kScene + "\"\n[[parameter]]\nkey = \"bond.beta\"\nmin = 1e-300\nmax = 1e-100\n"
             "log = true\n[[target]]\nquantity = \"n_bonds\"\nvalue = 397\n", ".toml");
  const Study s = load_study(f.path());
  EXPECT_NEAR(s.parameters[0].start / 1e-200, 1.0, 1e-12);
}

TEST(StudyParser, DefaultAlgorithmIsSbplx) {
  TempFile f(study_text(""), ".toml");
  EXPECT_EQ(load_study(f.path()).algorithm, Algorithm::kSbplx);
}

TEST(StudyParser, RejectsBadFilesNamingTheKey) {
  struct Case {
    std::string text, expect1, expect2;
  };
  const std::vector<Case> cases = {
      {study_text("algorithm = \"LBFGS\""), "algorithm", "SBPLX | BOBYQA | COBYLA"},
      {study_text("max_evaluation = 10"), "unknown key 'max_evaluation'", "max_evaluations"},
      {study_text("packings = 0"), "packings", "out of range"},
      {study_text("", "[[parameter]]\nkey = \"bond.E_Pa\"\nmin = 1\nmax = 2\n"), "parameter[2].key", "already"},
      {study_text("", "[[parameter]]\nkey = \"bond.gamma\"\nmin = 1\nmax = 2\n"), "bond.gamma", "unknown key"},
      {study_text("", "[[parameter]]\nkey = \"bond.beta\"\nmin = 0.3\nmax = 0.2\n"), "parameter[2].max", "must exceed"},
      {study_text("", "[[parameter]]\nkey = \"bond.nu\"\nmin = -5\nmax = 0.2\n"), "bond.nu", "at bound -5"},
      {study_text("", "[[target]]\nquantity = \"G_c\"\nvalue = 1\n"), "target[2].quantity", "K_Ic"},
      {study_text("", "[[target]]\nquantity = \"K_Ic\"\nconvention = \"paper\"\nvalue = 1e6\n"),
       "target[2].convention", "no convention"},
      {study_text("", "[[target]]\nquantity = \"c_l\"\nconvention = \"cycles\"\nvalue = 1\n"), "target[2].convention",
       "paper | physical"},
      {study_text("", "[[target]]\nquantity = \"n_bonds\"\nconvention = \"paper\"\nvalue = 1\n"),
       "target[2].convention", "no convention"},
      {study_text("", "[[target]]\nquantity = \"c_s\"\nconvention = \"paper\"\n"), "target[2].value", "missing"},
      {study_text("fixed = [\"bond.E_Pa\"]"), "fixed", "key=value"},
      {study_text("packings = 3\nfixed = [\"sample.deposit.seed=2\"]"), "fixed", "conflicts"},
      {"scene = \"" + kScene + "\"\n[[target]]\nquantity = \"nu\"\nconvention = \"paper\"\nvalue = 0.25\n", "parameter",
       "missing"},
      {"scene = \"nowhere.toml\"\n", "scene", "does not exist"},
      // The validation stage (inverse.h).
      {study_text("validate_candidates = -1"), "validate_candidates", "allowed: an integer in [0, 1000]"},
      {study_text("validate_candidates = 2.5"), "validate_candidates", "expected an integer"},
      {study_text("packings = 10\nvalidate_candidates = 3\nvalidation_seed_offset = 5"), "validation_seed_offset",
       "value 5 is out of range; allowed: an integer in [10, "},
      {study_text("packings = 4\nvalidation_packings = 2"), "validation_packings", "value 2 is out of range; allowed: an integer in [4, "},
      {study_text("packings = 4\nvalidate_candidates = 3\nvalidation_seed_offset = 100\nverify_seeds = [11, 103]"),
       "verify_seeds", "value 103 is a validation seed"},
      {study_text("packings = 4\nvalidate_candidates = 3\nverify_seeds = [3]"), "verify_seeds",
       "value 3 is a training seed"},
      {study_text("validate_candidates = 3\nfixed = [\"sample.deposit.seed=2\"]"), "fixed", "validation stage"},
  };
  for (const auto& c : cases) {
    TempFile f(c.text, ".toml");
    const std::string msg = input_error_of([&] { load_study(f.path()); });
    EXPECT_NE(msg.find(f.path()), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expect1), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expect2), std::string::npos) << msg;
  }
  EXPECT_NE(input_error_of([] { load_study("/nonexistent/study.toml"); }).find("cannot open"), std::string::npos);
}

TEST(Objective, IsTheWeightedRelativeSquaredError) {
  TempFile f(study_text("", "[[target]]\nquantity = \"n_bonds\"\nvalue = 400\nweight = 4\n"), ".toml");
  const Study s = load_study(f.path());
  Outputs y{};
  y[kClPaper] = 1480 * 1.1;
  y[kCsPaper] = 830 * 0.8;
  y[kNBonds] = 300;
  EXPECT_NEAR(objective_of(s, y), 0.01 + 0.04 + 4 * 0.0625, 1e-12);
}

TEST(Surrogate, EveryAlgorithmFindsTheKnownMinimum) {
  for (const char* alg : {"SBPLX", "BOBYQA", "COBYLA"}) {
    TempFile f(study_text(std::string("algorithm = \"") + alg + "\"\nmax_evaluations = 400"), ".toml");
    const Study s = load_study(f.path());
    Objective objective(s, surrogate);
    const StudyResult r = run_study(objective);
    EXPECT_TRUE(r.reached) << alg << ": " << r.stop_reason;
    EXPECT_NEAR(r.best.x[0] / kEAnswer, 1, 3e-4) << alg;
    EXPECT_NEAR(r.best.x[1] / kAlphaAnswer, 1, 3e-4) << alg;
    EXPECT_LE(r.calls, 400) << alg;
    EXPECT_EQ(r.runs + r.cache_hits, r.calls) << alg;
  }
}

TEST(Objective, CachePreventsReruns) {
  TempFile f(study_text(""), ".toml");
  const Study s = load_study(f.path());
  int model_calls = 0;
  Objective objective(s, [&](const std::vector<double>& x) {
    ++model_calls;
    return surrogate(x);
  });
  const double a = objective({2e10, 0.5});
  const double b = objective({2e10, 0.5});
  objective({2e10, 0.6});
  EXPECT_EQ(a, b);
  EXPECT_EQ(model_calls, 2);
  EXPECT_EQ(objective.calls(), 3);
  EXPECT_EQ(objective.runs(), 2);
  EXPECT_EQ(objective.cache_hits(), 1);
}

TEST(Objective, InterruptedStudyResumesFromItsLog) {
  TempFile f(study_text("max_evaluations = 60\nstop_when_reached = false"), ".toml");
  const Study s = load_study(f.path());
  const std::string log = temp_log("resume");

  // The uninterrupted reference.
  Objective whole(s, surrogate);
  const StudyResult ref = run_study(whole);
  ASSERT_EQ(ref.calls, 60);

  // Interrupted after 25 model runs (the exception stands in for a kill).
  int runs = 0;
  Objective first(s, [&](const std::vector<double>& x) {
    if (++runs > 25) throw std::runtime_error("interrupted");
    return surrogate(x);
  }, log);
  EXPECT_THROW(run_study(first), std::runtime_error);
  EXPECT_EQ(read_inverse_log(log).evaluations.size(), 25u);

  // Resumed: the 25 logged points are replayed from the cache, only the rest run.
  int resumed_runs = 0;
  Objective second(s, [&](const std::vector<double>& x) {
    ++resumed_runs;
    return surrogate(x);
  }, log);
  EXPECT_EQ(second.resumed(), 25);
  const StudyResult r = run_study(second);
  EXPECT_EQ(r.calls, ref.calls);
  EXPECT_EQ(r.runs, ref.runs - 25);
  EXPECT_EQ(resumed_runs, ref.runs - 25);
  EXPECT_EQ(r.best.x, ref.best.x);

  // Finished: a third pass replays everything without a single model run.
  Objective third(s, [](const std::vector<double>&) -> Outputs { throw std::logic_error("must not run"); }, log);
  const StudyResult again = run_study(third);
  EXPECT_EQ(again.runs, 0);
  EXPECT_EQ(again.cache_hits, again.calls);
  EXPECT_EQ(again.best.x, ref.best.x);
  std::filesystem::remove(log);
}

TEST(Objective, RefusesTheLogOfAnotherStudy) {
  TempFile f(study_text("max_evaluations = 5"), ".toml");
  TempFile g(study_text("max_evaluations = 5\nfixed = [\"bond.nu=0.3\"]"), ".toml");
  const std::string log = temp_log("fingerprint");
  Objective a(load_study(f.path()), surrogate, log);
  run_study(a);
  const std::string msg = input_error_of([&] { Objective b(load_study(g.path()), surrogate, log); });
  EXPECT_NE(msg.find("another study"), std::string::npos) << msg;
  EXPECT_NO_THROW(Objective(load_study(g.path()), surrogate, log, /*fresh=*/true));
  std::filesystem::remove(log);
}

// ---- The validation stage (inverse.h): a synthetic rock whose packings scatter chaotically.
//
// E = 2 E_b and nu = 0.15 + 0.2 alpha in expectation, so the answer is E_b = 5 GPa, alpha = 0.5;
// each packing adds noise that is a hash of the exact parameter bits and the seed (like the
// chaotic deposition: a 1-ulp change of x is another draw), sd 15 % on E and 0.03 on nu.
std::uint64_t splitmix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
// Roughly standard normal (the sum of 4 uniforms, scaled to unit variance), from the bits.
double chaos(const std::vector<double>& x, int seed, int stream) {
  std::uint64_t h = splitmix(std::uint64_t(seed) * 1000003u + std::uint64_t(stream));
  for (double v : x) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    h = splitmix(h ^ b);
  }
  double sum = 0;
  for (int i = 0; i < 4; ++i) {
    h = splitmix(h);
    sum += double(h >> 11) / double(1ull << 53) - 0.5;
  }
  return sum * std::sqrt(3.0);
}
Outputs rock_expected(const std::vector<double>& x) {
  Outputs y{};
  y[kEPhysical] = 2 * x[0];
  y[kNuPhysical] = 0.15 + 0.2 * x[1];
  y[kRhoBulk] = 1;
  return y;
}
Outputs rock_packing(const std::vector<double>& x, int seed) {
  Outputs y = rock_expected(x);
  y[kEPhysical] *= 1 + 0.15 * chaos(x, seed, 0);
  y[kNuPhysical] += 0.03 * chaos(x, seed, 1);
  return y;
}
constexpr double kRockE = 5e9, kRockAlpha = 0.5;

std::string rock_study(const std::string& head) {
  return "scene = \"" + kScene + "\"\n" + head +
         "\n[[parameter]]\nkey = \"bond.E_Pa\"\nmin = 1e9\nmax = 5e10\nstart = 3e9\nlog = true\n"
         "[[parameter]]\nkey = \"bond.alpha\"\nmin = 0.25\nmax = 1.0\nstart = 0.8\n"
         "[[target]]\nquantity = \"E\"\nconvention = \"physical\"\nvalue = 10e9\ntolerance = 0.02\n"
         "[[target]]\nquantity = \"nu\"\nconvention = \"physical\"\nvalue = 0.25\ntolerance = 0.03\n";
}

TEST(Validation, StudyKeysParseWithDefaults) {
  TempFile a(rock_study("packings = 4"), ".toml");
  const Study s = load_study(a.path());
  EXPECT_EQ(s.validate_candidates, 0);
  EXPECT_EQ(validation_seeds(s), (SeedBlock{1001, 4}));
  TempFile b(rock_study("packings = 4\nvalidate_candidates = 5\nvalidation_seed_offset = 2000\n"
                        "validation_packings = 16\nverify_seeds = [3001, 3002]"),
             ".toml");
  const Study t = load_study(b.path());
  EXPECT_EQ(t.validate_candidates, 5);
  EXPECT_EQ(training_seeds(t), (SeedBlock{1, 4}));
  EXPECT_EQ(validation_seeds(t), (SeedBlock{2001, 16}));
  const Study shipped = load_study(std::string(GRANLAB_STUDY_DATA_DIR) + "/studies/target_rock.toml");
  EXPECT_GT(shipped.validate_candidates, 1);
  EXPECT_GE(shipped.validation_packings, shipped.packings);
}

// The standard error is that of the mean over the packings, and an output every packing gives
// alike keeps its exact value with standard error 0.
TEST(Validation, EvaluationsCarryTheStandardErrorOverPackings) {
  TempFile f(rock_study("packings = 3"), ".toml");
  const Study s = load_study(f.path());
  Objective objective(s, PackingModel([](const std::vector<double>& x, int seed) {
    Outputs y = rock_expected(x);
    y[kNuPhysical] = 0.1 * seed;  // 0.1, 0.2, 0.3: mean 0.2, sd 0.1, se 0.1 / sqrt(3)
    y[kKIc] = 1e6 / 3;            // alike on every packing
    return y;
  }));
  objective({5e9, 0.5});
  const Evaluation& e = objective.evaluations().back();
  EXPECT_NEAR(e.y[kNuPhysical], 0.2, 1e-15);
  EXPECT_NEAR(e.se[kNuPhysical], 0.1 / std::sqrt(3.0), 1e-15);
  EXPECT_EQ(e.y[kKIc], 1e6 / 3);
  EXPECT_EQ(e.se[kKIc], 0);
  EXPECT_EQ(e.seeds, (SeedBlock{1, 3}));
  EXPECT_EQ(e.stage, Stage::kTraining);
}

// The winner's curse, staged by hand: a lucky point whose four training packings happen to
// average onto the targets, and the true optimum whose training packings are unlucky. The
// optimiser ranks the lucky point first; the validation stage must choose the true optimum.
TEST(Validation, RejectsALuckySeedCandidateInFavourOfTheTrueOptimum) {
  TempFile f(rock_study("packings = 4\nvalidate_candidates = 2\nvalidation_packings = 32"), ".toml");
  const Study s = load_study(f.path());
  const std::vector<double> lucky = {4.6e9, 0.62}, truth = {kRockE, kRockAlpha};
  std::vector<int> training_seen, validation_seen;
  Objective objective(s, PackingModel([&](const std::vector<double>& x, int seed) {
    (seed <= 4 ? training_seen : validation_seen).push_back(seed);
    Outputs y = rock_expected(x);  // lucky: E = 9.2 GPa (-8 %), nu = 0.274 (+9.6 %) in expectation
    const double sign = seed % 2 ? 1 : -1;
    if (seed <= 4) {  // the training draws: the lucky point's land on target, the truth's do not
      if (x == lucky) y[kEPhysical] = 10e9, y[kNuPhysical] = 0.25;
      else y[kEPhysical] *= 1.06, y[kNuPhysical] += 0.02;
    } else {          // the validation draws scatter symmetrically about the expectation
      y[kEPhysical] *= 1 + 0.03 * sign;
      y[kNuPhysical] += 0.01 * sign;
    }
    return y;
  }));
  objective(truth);
  objective(lucky);
  ASSERT_EQ(objective.best().x, lucky);
  EXPECT_TRUE(targets_reached(s, objective.best().y));  // on its own seeds, the lucky point "works"
  const Validation v = run_validation(objective, 2);
  ASSERT_EQ(v.candidates.size(), 2u);
  EXPECT_EQ(v.candidates[0].training.x, lucky);  // training order: the lucky point first
  EXPECT_EQ(v.candidates[v.chosen].training.x, truth);
  EXPECT_TRUE(targets_reached(s, v.candidates[v.chosen].validation.y));
  EXPECT_FALSE(targets_reached(s, v.candidates[0].validation.y));
  EXPECT_GT(v.candidates[0].validation.objective, 100 * v.candidates[v.chosen].validation.objective);
  // The validation seeds are the disjoint block 1001..1032, 32 packings per candidate.
  EXPECT_EQ(training_seen.size(), 8u);
  ASSERT_EQ(validation_seen.size(), 64u);
  for (int seed : validation_seen) EXPECT_TRUE(seed >= 1001 && seed <= 1032) << seed;
  EXPECT_EQ(v.candidates[v.chosen].validation.seeds, (SeedBlock{1001, 32}));
  EXPECT_EQ(v.candidates[v.chosen].validation.stage, Stage::kValidation);
}

// The whole study on the chaotic synthetic rock: SBPLX on 4 training packings picks a lucky
// draw (its training objective is far below what it gives on fresh seeds); the validation stage
// on 64 fresh packings picks a candidate that is truly closer to the answer, and "reached" is
// judged on the validation seeds. Then the study is replayed from its log without a model run.
TEST(Validation, ChaoticStudyChoosesOnFreshSeedsAndResumes) {
  TempFile f(rock_study("packings = 4\nmax_evaluations = 80\nstop_when_reached = false\ninitial_step = 0.2\n"
                        "validate_candidates = 6\nvalidation_packings = 64"),
             ".toml");
  const Study s = load_study(f.path());
  const std::string log = temp_log("validation");
  Objective objective(s, PackingModel(rock_packing), log);
  const StudyResult r = run_study(objective);
  ASSERT_TRUE(r.validated);
  ASSERT_EQ(r.candidates.size(), 6u);
  const Evaluation& luckiest = r.candidates.front().training;  // the training winner
  EXPECT_EQ(luckiest.x, objective.best().x);
  // The curse: the training winner's objective is a lucky draw, well below its own expectation.
  const double luckiest_true = objective_of(s, rock_expected(luckiest.x));
  EXPECT_LT(luckiest.objective, 0.5 * luckiest_true);
  // The validated choice is truly better than the training winner (noise-free objective).
  const double chosen_true = objective_of(s, rock_expected(r.best.x));
  EXPECT_LT(chosen_true, luckiest_true);
  EXPECT_NEAR(r.best.x[0] / kRockE, 1, 0.1);
  EXPECT_NEAR(r.best.x[1] / kRockAlpha, 1, 0.15);
  EXPECT_EQ(r.reached, targets_reached(s, r.validation.y));
  EXPECT_TRUE(std::isfinite(r.validation.se[kNuPhysical]) && r.validation.se[kNuPhysical] > 0);
  EXPECT_NEAR(r.validation.se[kNuPhysical], 0.03 / 8, 0.0015);  // sd 0.03 over 64 packings
  EXPECT_EQ(r.validation_runs, 6);

  // The log holds both stages, distinguishable; a replay runs nothing and gives the same answer.
  const InverseLog l = read_inverse_log(log);
  int validation_rows = 0;
  for (const auto& e : l.evaluations) {
    if (e.stage == Stage::kValidation) {
      ++validation_rows;
      EXPECT_EQ(e.seeds, (SeedBlock{1001, 64}));
    } else {
      EXPECT_EQ(e.seeds, (SeedBlock{1, 4}));
    }
    EXPECT_TRUE(std::isfinite(e.se[kEPhysical]));
  }
  EXPECT_EQ(validation_rows, 6);
  EXPECT_EQ(int(l.evaluations.size()), r.runs + r.validation_runs);
  Objective replay(s, PackingModel([](const std::vector<double>&, int) -> Outputs { throw std::logic_error("must not run"); }),
                   log);
  const StudyResult again = run_study(replay);
  EXPECT_EQ(again.runs + again.validation_runs, 0);
  EXPECT_EQ(again.best.x, r.best.x);
  EXPECT_EQ(again.validation.objective, r.validation.objective);
  // Another validation block is another set of draws: not answered from the cache.
  TempFile g(rock_study("packings = 4\nmax_evaluations = 80\nstop_when_reached = false\ninitial_step = 0.2\n"
                        "validate_candidates = 6\nvalidation_packings = 64\nvalidation_seed_offset = 5000"),
             ".toml");
  int runs = 0;
  Objective moved(load_study(g.path()), PackingModel([&](const std::vector<double>& x, int seed) {
    EXPECT_GT(seed, 5000);
    ++runs;
    return rock_packing(x, seed);
  }), log);
  const StudyResult shifted = run_study(moved);
  EXPECT_EQ(shifted.runs, 0);
  EXPECT_EQ(runs, 6 * 64);
  std::filesystem::remove(log);
}

// With stop_when_reached, a training best within the tolerances stops the search only if it
// holds on the validation seeds.
TEST(Validation, StopsOnlyWhenTheValidationSeedsAgree) {
  TempFile f(rock_study("packings = 4\nmax_evaluations = 60\ninitial_step = 0.2\nvalidate_candidates = 3\n"
                        "validation_packings = 64"),
             ".toml");
  const Study s = load_study(f.path());
  Objective objective(s, PackingModel(rock_packing));
  const StudyResult r = run_study(objective);
  if (r.reached) {
    EXPECT_EQ(r.stop_reason, "every target within its tolerance on the validation seeds");
    EXPECT_TRUE(targets_reached(s, r.validation.y));
  }
  // Without validation the same study stops at the first lucky training draw (earlier or at
  // the same call), and with it no earlier than that.
  TempFile g(rock_study("packings = 4\nmax_evaluations = 60\ninitial_step = 0.2"), ".toml");
  Objective naive(load_study(g.path()), PackingModel(rock_packing));
  const StudyResult n = run_study(naive);
  ASSERT_TRUE(n.reached) << n.stop_reason;
  EXPECT_LE(n.calls, r.calls);
  // The naive answer met the targets on its 4 training packings; if the validated search went
  // on past it, that answer failed on the validation seeds.
  if (r.calls > n.calls) {
    EXPECT_FALSE(targets_reached(s, objective.validate(n.best.x).y));
  }
  EXPECT_GE(r.validation_calls, int(r.candidates.size()));
}

// One real study through the DEM: the bond modulus alone, towards a paper-convention c_l
// well below the baseline's, within 8 evaluations. Wave speeds scale as sqrt(E_b), so the
// search must move E_b down from its start and the objective must fall.
TEST(WaveLabStudy, TinyStudyRunsEndToEnd) {
  TempFile f("scene = \"" + kScene + "\"\nmax_evaluations = 8\ninitial_step = 0.3\n"
             "[[parameter]]\nkey = \"bond.E_Pa\"\nmin = 2e9\nmax = 2e10\nstart = 2e10\nlog = true\n"
             "[[target]]\nquantity = \"c_l\"\nconvention = \"paper\"\nvalue = 1480\ntolerance = 0.01\n",
             ".toml");
  const Study s = load_study(f.path());
  const std::string log = temp_log("dem");
  Objective objective(s, wave_lab_model(s), log);
  const StudyResult r = run_study(objective);
  EXPECT_LE(r.calls, 8);
  EXPECT_EQ(std::size_t(r.runs), read_inverse_log(log).evaluations.size());
  const Evaluation& start = objective.evaluations().front();
  EXPECT_NEAR(start.x[0] / 2e10, 1, 1e-12);
  EXPECT_GT(start.y[kNBonds], 0);
  EXPECT_LT(r.best.objective, start.objective);
  EXPECT_LT(r.best.x[0], 2e10);
  std::filesystem::remove(log);
}

// The K_Ic target (inverse.h): the Griffith laboratory's strengths, and the fitted macroscopic
// K_Ic, are exactly proportional to the bond toughness (linear network up to the first new
// break; the criterion K_tip >= K_Ic_b), and do not depend on E_b, which is what lets a study
// derive K_Ic_b = target / k instead of searching for it.
TEST(GriffithTarget, MacroscopicToughnessScalesExactlyWithBondToughness) {
  GriffithLabSettings g;
  g.rows = 24;
  g.columns = 41;
  g.cracks = {4, 6, 10, 16};
  const GriffithLabResult a = run_griffith_lab(kScene, {"bond.K_Ic_Pa_sqrt_m=1e6"}, g);
  const GriffithLabResult b = run_griffith_lab(kScene, {"bond.K_Ic_Pa_sqrt_m=2.5e6"}, g);
  const GriffithLabResult c = run_griffith_lab(kScene, {"bond.K_Ic_Pa_sqrt_m=1e6", "bond.E_Pa=5e9"}, g);
  ASSERT_TRUE(std::isfinite(a.K_Ic_Pa_sqrt_m) && a.K_Ic_Pa_sqrt_m > 0);
  // The strengths carry the exact proportionality (to round-off: 2e-16 measured). The fitted
  // constants inherit the fit's stopping tolerance as well: a one-ulp change of one strength
  // moved the fitted K_Ic by 7e-9 and a0 by a few 1e-9, so those are held to 1e-7.
  for (std::size_t i = 0; i < a.strength_Pa.size(); ++i)
    EXPECT_NEAR(b.strength_Pa[i] / a.strength_Pa[i] / 2.5, 1, 1e-9) << "crack " << g.cracks[i];
  EXPECT_NEAR(b.K_Ic_Pa_sqrt_m / a.K_Ic_Pa_sqrt_m / 2.5, 1, 1e-7);
  EXPECT_NEAR(b.a0_m / a.a0_m, 1, 1e-6);  // a0 is the less sharply converged parameter
  EXPECT_NEAR(c.K_Ic_Pa_sqrt_m / a.K_Ic_Pa_sqrt_m, 1, 1e-7);
  // Strength falls with crack length, as Griffith's law says.
  EXPECT_GT(a.strength_Pa.front(), a.strength_Pa.back());
}

TEST(GriffithTarget, TargetRockStudyParses) {
  const Study s = load_study(std::string(GRANLAB_STUDY_DATA_DIR) + "/studies/target_rock.toml");
  const Target* k = find_target(s, Quantity::kKIc);
  ASSERT_NE(k, nullptr);
  EXPECT_DOUBLE_EQ(k->value, 1e6);
  EXPECT_NE(find_target(s, Quantity::kE), nullptr);
  EXPECT_NE(find_target(s, Quantity::kNu), nullptr);
  EXPECT_GE(s.packings, 3);
  EXPECT_GE(s.griffith.cracks.size(), 3u);
  EXPECT_FALSE(s.verify_seeds.empty());
  for (const auto& p : s.parameters) EXPECT_NE(p.key, "bond.K_Ic_Pa_sqrt_m");
  // The bond toughness cannot be free beside a K_Ic target (it is derived).
  TempFile f(study_text("", "[[parameter]]\nkey = \"bond.K_Ic_Pa_sqrt_m\"\nmin = 1e5\nmax = 1e7\n"
                            "[[target]]\nquantity = \"K_Ic\"\nvalue = 1e6\n"),
             ".toml");
  const std::string msg = input_error_of([&] { load_study(f.path()); });
  EXPECT_NE(msg.find("derived"), std::string::npos) << msg;
  // K_Ic has no convention, and a [griffith] table is checked.
  TempFile g(study_text("[griffith]\ncracks = [6, 50]\n", "[[target]]\nquantity = \"K_Ic\"\nvalue = 1e6\n"), ".toml");
  EXPECT_NE(input_error_of([&] { load_study(g.path()); }).find("griffith.cracks"), std::string::npos);
}

}  // namespace
}  // namespace granlab::inverse
