#include "calibrate/law.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "temp_file.h"

namespace granlab::calibrate {
namespace {

using testing::input_error_of;
using testing::TempFile;

Law sample_law() {
  Law law;
  law.E_Pa = Estimate{2.9234567890123e9, 1.25e7};
  law.nu = Estimate{0.2705918, 0.0031};
  law.rho_bulk_kg_m3 = Estimate{1670.0, std::nullopt};
  law.K_Ic_Pa_sqrt_m = Estimate{1.0e6, 2.0e4};
  law.a0_m = Estimate{2.0e-4, std::nullopt};
  law.diagnostics = {"c_l: one row"};
  law.provenance.inputs = {{"data/calibrate/elastic_waves.csv", "abc123", "elastic"}};
  law.provenance.granlab_version = "0.1.0";
  law.provenance.date_utc = "2025-01-31T12:00:00Z";
  law.provenance.seeds = {1, 2, 3};
  law.provenance.fits = {{"elastic", {{"n_rows", 3}}}};
  return law;
}

void expect_same(const std::optional<Estimate>& a, const std::optional<Estimate>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  EXPECT_EQ(a->value, b->value);  // exact: JSON numbers round-trip
  EXPECT_EQ(a->sigma, b->sigma);
}

TEST(Law, RoundTripIsExact) {
  const Law law = sample_law();
  TempFile f("", ".json");
  write_law(f.path(), law);
  const Law back = read_law(f.path());
  expect_same(back.E_Pa, law.E_Pa);
  expect_same(back.nu, law.nu);
  expect_same(back.rho_bulk_kg_m3, law.rho_bulk_kg_m3);
  expect_same(back.K_Ic_Pa_sqrt_m, law.K_Ic_Pa_sqrt_m);
  expect_same(back.a0_m, law.a0_m);
  EXPECT_FALSE(back.C11_Pa);
  EXPECT_EQ(back.diagnostics, law.diagnostics);
  EXPECT_EQ(back.provenance.seeds, law.provenance.seeds);
  EXPECT_EQ(back.provenance.inputs[0].sha256, "abc123");
  EXPECT_EQ(back.provenance.fits, law.provenance.fits);
  EXPECT_EQ(law_to_json(back), law_to_json(law));
  // No temporary file is left beside it.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(f.path()).parent_path()))
    files += e.path().string().rfind(f.path() + ".tmp", 0) == 0;
  EXPECT_EQ(files, 0);
}

TEST(Law, AbsentIsAbsentNotZero) {
  Law law;
  law.C11_Pa = Estimate{1e9, 1e7};
  law.C22_Pa = Estimate{1e9, std::nullopt};
  law.C66_Pa = Estimate{0.5e9, 1e6};
  const nlohmann::json j = law_to_json(law);
  EXPECT_FALSE(j.contains("E_Pa"));
  EXPECT_FALSE(j.contains("nu"));
  EXPECT_FALSE(j["C_Pa"].contains("C12"));
  EXPECT_FALSE(j["sigma"]["C_Pa"].contains("C22"));
  EXPECT_EQ(j["convention"], "plane_strain");
  const Law back = law_from_json(j, "test");
  EXPECT_FALSE(back.C12_Pa);
  expect_same(back.C66_Pa, law.C66_Pa);
}

TEST(Law, ValidationNamesTheKey) {
  auto error = [](const std::string& text) {
    TempFile f(text, ".json");
    return input_error_of([&] { read_law(f.path()); });
  };
  std::string m = error(R"({"E_Pa": 1e9, "Young": 3, "convention": "plane_strain"})");
  EXPECT_NE(m.find("'Young'"), std::string::npos) << m;
  EXPECT_NE(m.find("E_Pa"), std::string::npos) << m;  // the allowed keys are listed

  m = error(R"({"nu": 0.7, "convention": "plane_strain"})");
  EXPECT_NE(m.find("'nu'"), std::string::npos) << m;
  EXPECT_NE(m.find("0.7"), std::string::npos) << m;
  EXPECT_NE(m.find("0.5"), std::string::npos) << m;

  m = error(R"({"E_Pa": "big", "convention": "plane_strain"})");
  EXPECT_NE(m.find("'E_Pa'"), std::string::npos) << m;

  m = error(R"({"E_Pa": 1e9, "sigma": {"nu": 0.01}, "convention": "plane_strain"})");
  EXPECT_NE(m.find("sigma.nu"), std::string::npos) << m;

  m = error(R"({"E_Pa": 1e9, "sigma": {"E_Pa": -1}, "convention": "plane_strain"})");
  EXPECT_NE(m.find("sigma.E_Pa"), std::string::npos) << m;

  m = error(R"({"E_Pa": 1e9, "sigma": {"E_Pa": {"value": 1}}, "convention": "plane_strain"})");
  EXPECT_NE(m.find("sigma.E_Pa"), std::string::npos) << m;

  m = error(R"({"E_Pa": 1e9, "convention": "plane_stress"})");
  EXPECT_NE(m.find("'convention'"), std::string::npos) << m;

  m = error(R"({"E_Pa": 1e9})");
  EXPECT_NE(m.find("'convention'"), std::string::npos) << m;

  m = error(R"({"C_Pa": {"C11": 1e9, "C22": 1e9, "C12": 2e9, "C66": 1e8}, "convention": "plane_strain"})");
  EXPECT_NE(m.find("C_Pa.C12"), std::string::npos) << m;

  m = error(R"({"C_Pa": {"C11": 1e9, "C33": 1}, "convention": "plane_strain"})");
  EXPECT_NE(m.find("C_Pa.C33"), std::string::npos) << m;

  m = error(R"({"E_Pa": 1e9, "nu": 0.2, "C_Pa": {"C11": 1e9}, "convention": "plane_strain"})");
  EXPECT_NE(m.find("C_Pa"), std::string::npos) << m;

  m = error(R"({"E_Pa": 1e9, "provenance": {"seeds": [1.5]}, "convention": "plane_strain"})");
  EXPECT_NE(m.find("provenance.seeds"), std::string::npos) << m;

  m = error("{\"E_Pa\": 1e9,\n");
  EXPECT_NE(m.find("JSON"), std::string::npos) << m;

  // A number beyond a double: the JSON parser's out_of_range, not its parse_error.
  m = error(R"({"K_Ic_Pa_sqrt_m": 2e655, "convention": "plane_strain"})");
  EXPECT_NE(m.find("2e655"), std::string::npos) << m;
  EXPECT_NE(m.find("out of range"), std::string::npos) << m;

  m = input_error_of([] { read_law("/nonexistent/law.json"); });
  EXPECT_NE(m.find("/nonexistent/law.json"), std::string::npos) << m;
}

TEST(Law, MergeCombinesElasticAndGriffith) {
  Law elastic;
  elastic.E_Pa = Estimate{2.9e9, 1e7};
  elastic.nu = Estimate{0.27, 0.003};
  elastic.rho_bulk_kg_m3 = Estimate{1670, std::nullopt};
  elastic.provenance.inputs = {{"e.csv", "aa", "elastic"}};
  elastic.provenance.fits = {{"elastic", {{"n_rows", 4}}}};
  Law griffith;
  griffith.K_Ic_Pa_sqrt_m = Estimate{1e6, 1e4};
  griffith.a0_m = Estimate{2e-4, 1e-5};
  griffith.provenance.inputs = {{"g.csv", "bb", "griffith"}};
  griffith.provenance.seeds = {9};
  griffith.provenance.fits = {{"griffith", {{"n_rows", 12}}}};
  const Law m = merge_laws({elastic, griffith}, {"elastic.json", "griffith.json"});
  expect_same(m.E_Pa, elastic.E_Pa);
  expect_same(m.K_Ic_Pa_sqrt_m, griffith.K_Ic_Pa_sqrt_m);
  EXPECT_EQ(m.provenance.inputs.size(), 2u);
  EXPECT_EQ(m.provenance.seeds, std::vector<long long>{9});
  EXPECT_TRUE(m.provenance.fits.contains("elastic") && m.provenance.fits.contains("griffith"));

  const std::string err = input_error_of([&] { merge_laws({elastic, elastic}, {"a.json", "b.json"}); });
  EXPECT_NE(err.find("E_Pa"), std::string::npos) << err;
  EXPECT_NE(err.find("a.json"), std::string::npos) << err;
}

TEST(Law, FromFitsKeepsUndeterminedAbsent) {
  const ElasticFit undetermined = fit_elastic({{1500, 0, 1670}});
  const Law law = law_from_fit(undetermined, Provenance{});
  const nlohmann::json j = law_to_json(law);
  EXPECT_FALSE(j.contains("E_Pa"));
  EXPECT_FALSE(j.contains("nu"));
  EXPECT_TRUE(j.contains("rho_bulk_kg_m3"));
  EXPECT_FALSE(j["diagnostics"].empty());
  EXPECT_NO_THROW(law_from_json(j, "test"));
}

// A hand-written law says where its numbers come from in provenance.note; a fit's law has no
// note, and its file no "note" key.
TEST(Law, HandWrittenNoteIsKeptAndAFitsLawHasNone) {
  Law law = sample_law();
  law.provenance.note = "example only: E and nu from the paper's Table 1";
  TempFile f("", ".json");
  write_law(f.path(), law);
  EXPECT_EQ(read_law(f.path()).provenance.note, law.provenance.note);
  EXPECT_FALSE(law_to_json(sample_law())["provenance"].contains("note"));
  const std::string m = input_error_of([] {
    law_from_json(nlohmann::json::parse(R"({"convention": "plane_strain", "provenance": {"note": 3}})"), "test");
  });
  EXPECT_NE(m.find("provenance.note"), std::string::npos) << m;
}

// The steps of `granlab calibrate`: the griffith law records its robust loss; merging law
// files records each file as an input of kind "law".
TEST(Law, CalibrationStepsRecordTheirInputs) {
  const std::string csv = std::string(GRANLAB_CALIBRATE_DATA_DIR) + "/griffith_flat.csv";
  GriffithOptions options;
  options.loss = RobustLoss::kHuber;
  const GriffithCalibration g = calibrate_griffith(csv, std::nullopt, options);
  EXPECT_EQ(g.law.provenance.fits["griffith"]["loss"]["kind"], "huber");
  EXPECT_EQ(g.law.provenance.fits["griffith"]["loss"]["scale_log"], options.loss_scale);
  ASSERT_EQ(g.law.provenance.inputs.size(), 1u);
  EXPECT_EQ(g.law.provenance.inputs[0].kind, "griffith");

  const ElasticCalibration e = calibrate_elastic(std::string(GRANLAB_CALIBRATE_DATA_DIR) + "/elastic_waves.csv");
  TempFile ef("", ".json"), gf("", ".json");
  write_law(ef.path(), e.law);
  write_law(gf.path(), g.law);
  const Law merged = merge_law_files({ef.path(), gf.path()});
  expect_same(merged.E_Pa, e.law.E_Pa);
  expect_same(merged.K_Ic_Pa_sqrt_m, g.law.K_Ic_Pa_sqrt_m);
  ASSERT_EQ(merged.provenance.inputs.size(), 4u);
  EXPECT_EQ(merged.provenance.inputs[2].path, ef.path());
  EXPECT_EQ(merged.provenance.inputs[3].kind, "law");
}

TEST(Law, ProvenanceHashesTheInput) {
  TempFile f("abc", ".csv");
  const Provenance p = make_provenance(f.path(), "elastic", {4, 5});
  ASSERT_EQ(p.inputs.size(), 1u);
  EXPECT_EQ(p.inputs[0].sha256, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(p.granlab_version, GRANLAB_VERSION);
  EXPECT_EQ(p.date_utc.size(), 20u);
  EXPECT_EQ(p.date_utc.back(), 'Z');
}

}  // namespace
}  // namespace granlab::calibrate
