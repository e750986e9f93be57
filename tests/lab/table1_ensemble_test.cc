#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "dem/scene/scene.h"
#include "dem/labs/wave_lab.h"
#include "lab/table1.h"
#include "lab/table1_ensemble.h"
#include "lab/table1_fit.h"
#include "lab/table1_scan.h"

namespace granlab::lab {
namespace {

TEST(Table1Ensemble, MeanAndStandardErrorOfTheMean) {
  const MeanSe m = mean_se({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  EXPECT_NEAR(m.se, 1.0 / std::sqrt(3.0), 1e-15);  // sd 1 over sqrt(3)
  EXPECT_EQ(m.n, 3);
  EXPECT_EQ(mean_se({5.0}).se, 0.0);
  EXPECT_TRUE(std::isnan(mean_se({}).mean));
  // A packing without a reading is left out and counted.
  const MeanSe g = mean_se({1.0, std::nan(""), 3.0});
  EXPECT_DOUBLE_EQ(g.mean, 2.0);
  EXPECT_EQ(g.n, 2);
  EXPECT_TRUE(std::isnan(mean_se({std::nan("")}).mean));
}

TEST(Table1Ensemble, HalfTheBondModulusIsHalfTheRecipes) {
  const nlohmann::json paper = load_paper_table1();
  const std::map<std::string, std::pair<double, double>> own = {{"bond.E_Pa", {20e9, 6.54e9}}};
  const auto c3 = scaled_changes(paper["cases"][2], own);  // test 3: 1/2 E_b, gap 0.5 mm
  ASSERT_EQ(c3.size(), 2u);
  EXPECT_EQ(c3[0], "bond.E_Pa=3270000000");
  EXPECT_EQ(c3[1], "bond.bonding_gap_m=0.5e-3");  // the paper's gap, unscaled
  EXPECT_TRUE(scaled_changes(paper["cases"][0], own).empty());
}

TEST(Table1Ensemble, ReadingsAreThoseOfEachSeedsOwnRun) {
  Table1Recipe r{paper_table1_scene(), {"bond.E_Pa=8e9"}, 2, 4};
  const auto cases = run_table1_cases(r, {1, 2}, false);
  ASSERT_EQ(cases.size(), 2u);
  ASSERT_EQ(cases[1].changes, std::vector<std::string>{"bond.E_Pa=4000000000"});
  for (int k = 0; k < 2; ++k) {
    const dem::WaveLabResult w = dem::run_wave_lab(
        dem::load_scene(r.scene, {"bond.E_Pa=8e9", "bond.E_Pa=4e9", "sample.deposit.seed=" + std::to_string(4 + k)}));
    EXPECT_EQ(cases[1].c_l_m_s[k], w.paper.c_l_m_s);
    EXPECT_EQ(cases[1].c_s_m_s[k], w.paper.c_s_m_s);
    EXPECT_EQ(cases[1].n_bonds[k], double(w.n_bonds));
  }
  // Another seed is another packing.
  EXPECT_NE(cases[0].n_bonds[0] * 1e6 + cases[0].c_l_m_s[0], cases[0].n_bonds[1] * 1e6 + cases[0].c_l_m_s[1]);
  const nlohmann::json j = table1_cases_json(cases, 0.05, false);
  EXPECT_EQ(j[0]["c_l_m_s"]["mean"].get<double>(), 0.5 * (cases[0].c_l_m_s[0] + cases[0].c_l_m_s[1]));
  EXPECT_EQ(j[0]["n_bonds"]["paper"].get<double>(), 397);
}

TEST(Table1Ensemble, ABadRecipeKeyNamesTheTestBeforeAnyRun) {
  Table1Recipe r{paper_table1_scene(), {"sample.deposit.friction=-1"}, 20, 1};
  try {
    check_table1_recipe(r);
    FAIL() << "accepted a negative friction";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample.deposit.friction"), std::string::npos) << e.what();
  }
  EXPECT_THROW(run_table1_cases({paper_table1_scene(), {}, 0, 1}, {1}, false), InputError);
  EXPECT_THROW(run_table1_cases({paper_table1_scene(), {}, 1, 1}, {7}, false), InputError);
}

TEST(Table1Scan, ParetoFrontKeepsWhatNothingBeats) {
  std::vector<RecipeReading> r(4);
  auto set = [](RecipeReading& x, double a, double b, double c) { x.miss_ratio = a, x.miss_gap = b, x.miss_bonds = c; };
  set(r[0], -0.1, 0.1, 0.1);
  set(r[1], 0.2, -0.2, 0.2);   // worse than r[0] on all three (signs do not count)
  set(r[2], 0.05, 0.3, 0.1);   // better on the ratio
  set(r[3], -0.1, 0.1, 0.1);   // equal to r[0]: neither beats the other
  mark_pareto(r);
  EXPECT_TRUE(r[0].pareto);
  EXPECT_FALSE(r[1].pareto);
  EXPECT_TRUE(r[2].pareto);
  EXPECT_TRUE(r[3].pareto);
}

std::string write_scan(const std::string& name, const std::string& body) {
  const std::string path = std::string(GRANLAB_TEST_TMP) + "/" + name;
  std::ofstream(path) << "scene = \"" << paper_table1_scene() << "\"\n" << body;
  return path;
}

TEST(Table1Scan, GridIsEveryCombinationThenTheListedRecipes) {
  const Table1Scan s = load_table1_scan(write_scan("grid.toml",
                                                   "packings = 3\n[grid]\n\"sample.deposit.friction\" = [0.3, 1.0]\n"
                                                   "\"sample.deposit.radius_spread\" = [0.0, 0.05, 0.1]\n"
                                                   "[[recipe]]\nname = \"wide\"\nset = [\"sample.deposit.width_m=0.05\"]\n"));
  ASSERT_EQ(s.recipes.size(), 7u);
  EXPECT_EQ(s.recipes[0].name, "friction=0.3 radius_spread=0");
  EXPECT_EQ(s.recipes[5].sets, (std::vector<std::string>{"sample.deposit.friction=1", "sample.deposit.radius_spread=0.10000000000000001"}));
  EXPECT_EQ(s.recipes[6].name, "wide");
  EXPECT_EQ(s.packings, 3);
}

TEST(Table1Scan, BadScanFilesAreRefusedNamingTheKey) {
  auto refused = [](const std::string& file, const std::string& needle) {
    try {
      load_table1_scan(file);
    } catch (const InputError& e) {
      return std::string(e.what()).find(needle) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(refused(write_scan("none.toml", "packings = 3\n"), "'recipe'"));
  EXPECT_TRUE(refused(write_scan("table.toml", "[grid]\n\"sample.deposit.friction\" = [{a = 1}]\n"), "grid.sample.deposit.friction"));
  EXPECT_TRUE(refused(write_scan("empty.toml", "[grid]\n\"sample.deposit.friction\" = []\n"), "non-empty array"));
  EXPECT_TRUE(refused(write_scan("key.toml", "[[recipe]]\nset = [\"sample.deposit.frictio=1\"]\n"), "frictio"));
  EXPECT_TRUE(refused(write_scan("range.toml", "[grid]\n\"sample.deposit.friction\" = [-2]\n"), "friction"));
}

TEST(Table1Scan, WritesItsTableAndFiguresOnceEveryRecipeHasRun) {
  const std::string dir = std::string(GRANLAB_TEST_TMP) + "/scan_out";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const Table1Scan s = load_table1_scan(write_scan("one.toml", "packings = 1\n[[recipe]]\nname = \"r\"\nset = []\n"));
  const nlohmann::json j = run_table1_scan(s, dir, false);
  ASSERT_EQ(j["recipes"].size(), 1u);
  EXPECT_TRUE(j["recipes"][0]["pareto"].get<bool>());  // alone, nothing beats it
  // Test 3 adds bonds to test 1's packing, and the paper's convention reads a gain.
  EXPECT_GT(j["recipes"][0]["bonds_test3"]["mean"].get<double>(), j["recipes"][0]["bonds_test1"]["mean"].get<double>());
  EXPECT_GT(j["recipes"][0]["gap_gain"]["mean"].get<double>(), 1.0);
  for (const char* f : {"table1_scan.csv", "table1_scan.json", "table1_pareto.png", "table1_tradeoff.png"})
    EXPECT_GT(std::filesystem::file_size(dir + "/" + f), 100u) << f;
  std::ifstream csv(dir + "/table1_scan.csv");
  std::string header, row, extra;
  std::getline(csv, header), std::getline(csv, row);
  EXPECT_EQ(header.rfind("recipe,sets,ratio,", 0), 0u);
  EXPECT_EQ(row.rfind("\"r\",\"\",", 0), 0u) << row;
  EXPECT_FALSE(std::getline(csv, extra));
}

// At an interior optimum of F = ln^2(c_l / p_l) + ln^2(c_s / p_s) over ln E_b, with both speeds
// proportional to sqrt(E_b), dF / d ln E_b = ln(c_l / p_l) + ln(c_s / p_s) = 0: the fitted
// speeds' product is the paper's, whatever c_s / c_l the packing gives.
TEST(Table1Fit, FittedModulusMatchesTheProductOfTheSpeeds) {
  Table1Recipe r{paper_table1_scene(), {}, 1, 1};
  Table1FitOptions o;
  o.max_evaluations = 24;
  const Table1Fit f = fit_table1(r, o, false);
  ASSERT_EQ(f.cases.size(), 6u);
  const double cl = f.cases[0].c_l_m_s[0], cs = f.cases[0].c_s_m_s[0];
  EXPECT_NEAR(std::log(cl * cs / (1480.0 * 830.0)), 0.0, 0.01) << "c_l " << cl << ", c_s " << cs;
  EXPECT_LE(f.evaluations, 24);
  EXPECT_GT(f.E_b_Pa, o.E_min_Pa);
  EXPECT_LT(f.E_b_Pa, o.E_max_Pa);
  EXPECT_THROW(fit_table1({paper_table1_scene(), {"bond.alpha=0.5"}, 1, 1}, o, false), InputError);
}

}  // namespace
}  // namespace granlab::lab
