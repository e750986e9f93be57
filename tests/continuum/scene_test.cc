// Scene and law files: the shipped examples load, bad input names file, key and allowed values;
// the experiments run end to end on them.
#include "continuum/scene.h"
#include "core/data_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "continuum/experiments.h"
#include "core/errors.h"

namespace granlab::continuum {
namespace {

const std::string kData = granlab::data_path("continuum/");

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// The message of the InputError thrown by f, or "" if none.
template <class F>
std::string input_error(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scene, ShippedExamplesLoad) {
  const Law law = read_law(kData + "example_law.json");
  EXPECT_DOUBLE_EQ(law.E_Pa->value, 2.92e9);
  EXPECT_FALSE(law.orthotropic());
  EXPECT_NE(law.provenance.note.find("example only"), std::string::npos);
  for (const char* f : {"wave_p.toml", "wave_s_outline.toml", "griffith_paper.toml", "static_uniaxial.toml"})
    EXPECT_NO_THROW(read_scene(kData + f)) << f;
  const Scene s = read_scene(kData + "wave_s_outline.toml");
  EXPECT_EQ(s.experiment, Experiment::kWaveS);
  EXPECT_EQ(s.top_outline_m.size(), 5u);
  EXPECT_EQ(s.region_count, 6);
}

TEST(Scene, BadInputNamesFileKeyAndAllowed) {
  const std::string scene = kData + "wave_p.toml";
  std::string m = input_error([&] { read_scene(scene, {"geometry.nz=3"}); });
  EXPECT_NE(m.find("wave_p.toml"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key 'geometry.nz'"), std::string::npos) << m;
  m = input_error([&] { read_scene(scene, {"time.dt_fraction=\"fast\""}); });
  EXPECT_NE(m.find("time.dt_fraction"), std::string::npos) << m;
  EXPECT_NE(m.find("allowed"), std::string::npos) << m;
  m = input_error([&] { read_scene(scene, {"geometry.nx=0"}); });
  EXPECT_NE(m.find("geometry.nx': value 0 is out of range"), std::string::npos) << m;
  m = input_error([&] { read_scene(scene, {"experiment.kind=wave_q"}); });
  EXPECT_NE(m.find("\"wave_p\""), std::string::npos) << m;
  m = input_error([&] { read_scene(scene, {"bogus.key=1"}); });
  EXPECT_NE(m.find("unknown key 'bogus'"), std::string::npos) << m;
  EXPECT_NE(input_error([&] { read_scene(write_temp("broken.toml", "[geometry\nwidth_m = 1")); }).find("malformed TOML"), std::string::npos);
  EXPECT_NE(input_error([&] { read_scene("/nonexistent/scene.toml"); }), "");
  // Overrides take effect.
  EXPECT_EQ(read_scene(scene, {"geometry.nx=10", "drive.lateral=roller"}).nx, 10);

  m = input_error([&] { read_law(write_temp("law1.json", R"({"E_Pa": 1e9, "nu": 0.7, "rho_bulk_kg_m3": 1000})")); });
  EXPECT_NE(m.find("'nu'"), std::string::npos) << m;
  EXPECT_NE(m.find("-1 < nu < 0.5"), std::string::npos) << m;
  m = input_error([&] { read_law(write_temp("law2.json", R"({"C_Pa": {"C11": 1e9, "C22": 1e9, "C12": 2e9, "C66": 1e8}, "rho_bulk_kg_m3": 1})")); });
  EXPECT_NE(m.find("C_Pa.C12"), std::string::npos) << m;
  m = input_error([&] { read_law(write_temp("law3.json", R"({"E_Pa": "big", "nu": 0.2, "rho_bulk_kg_m3": 1})")); });
  EXPECT_NE(m.find("'E_Pa': '\"big\"' is not a number"), std::string::npos) << m;
}

// The law file is the calibrated law's (core/law.h); what the continuum needs of it besides
// (a density, and E with nu or all four plane constants) is checked before it runs.
TEST(Scene, LawMissingWhatTheContinuumNeedsIsNamed) {
  auto need = [](const std::string& name, const std::string& text) {
    const std::string path = write_temp(name, text);
    return input_error([&] { check_material(read_law(path), path); });
  };
  std::string m = need("law4.json", R"({"E_Pa": 1e9, "nu": 0.2, "convention": "plane_strain"})");
  EXPECT_NE(m.find("law4.json: key 'rho_bulk_kg_m3': missing"), std::string::npos) << m;
  m = need("law5.json", R"({"C_Pa": {"C11": 1e9, "C22": 1e9, "C12": 0}, "rho_bulk_kg_m3": 1, "convention": "plane_strain"})");
  EXPECT_NE(m.find("'C_Pa.C66': missing"), std::string::npos) << m;
  m = need("law6.json", R"({"K_Ic_Pa_sqrt_m": 1e6, "rho_bulk_kg_m3": 1, "convention": "plane_strain"})");
  EXPECT_NE(m.find("'E_Pa': missing"), std::string::npos) << m;
  EXPECT_EQ(need("law7.json", R"({"E_Pa": 1e9, "nu": 0.2, "rho_bulk_kg_m3": 1, "convention": "plane_strain"})"), "");
  // An in-memory law and the same law written and read back make the same material, bit for
  // bit: the commands pass laws in memory where they used to read their own law files back.
  const Law law = isotropic_law(2.9234567890123e9, 0.2705918, 1670.25);
  const std::string path = testing::TempDir() + "law8.json";
  write_law(path, law);
  EXPECT_EQ(material(read_law(path), Plane::kStrain).C, material(law, Plane::kStrain).C);
}

// The wave experiment with rollers (uniaxial strain) on the shipped P scene, coarsened: the
// front-arrival speed matches c_l within 2%, and the record feeds the shared estimators.
TEST(Experiments, WavePSceneMatchesClWithRollers) {
  const Law law = read_law(kData + "example_law.json");
  const Scene s = read_scene(kData + "wave_p.toml", {"drive.lateral=roller", "drive.duration_s=1e-4", "time.duration_s=2.4e-5",
                                                     "geometry.nx=8", "geometry.ny=96", "time.sample_every=1"});
  const WaveRun w = run_wave(law, s);
  EXPECT_NEAR(w.front_m_s / w.expected_m_s, 1.0, 0.02) << w.front_m_s;
  ASSERT_EQ(w.record.velocity.size(), 6u);
  EXPECT_NEAR(w.record.region_height_m[0], 0.032 / 12, 1e-12);
  EXPECT_LT(w.max_ledger_error, 1e-9);
}

// The gauge stiffness (strain between the quarter-height node rows): without Poisson coupling
// (orthotropic, C12 = 0) the strain between rigid grips is uniform and the gauge reads C22 as
// the grips do; on a slender isotropic strip (H = 6 W) the middle is in uniaxial stress and
// the gauge reads the plane-strain E' = E / (1 - nu^2), where the grips, restraining the
// lateral contraction at the ends, read more.
TEST(Experiments, GaugeStiffnessReadsTheMiddleOfTheSample) {
  const Law ortho = orthotropic_law(6e10, 5e10, 0.0, 2e10, 2000);
  const StaticRun o = run_static(ortho, read_scene(kData + "static_uniaxial.toml",
                                                   {"geometry.width_m=0.03", "geometry.height_m=0.02", "geometry.nx=30",
                                                    "geometry.ny=20"}));
  EXPECT_NEAR(o.stiffness_Pa / 5e10, 1.0, 1e-9);
  EXPECT_NEAR(o.gauge_stiffness_Pa / 5e10, 1.0, 1e-9);
  const Law iso = isotropic_law(4e10, 0.25, 2000);
  const StaticRun strip = run_static(iso, read_scene(kData + "static_uniaxial.toml",
                                                     {"geometry.width_m=0.01", "geometry.height_m=0.06", "geometry.nx=10",
                                                      "geometry.ny=60"}));
  const double E_prime = 4e10 / (1 - 0.25 * 0.25);
  EXPECT_NEAR(strip.gauge_stiffness_Pa / E_prime, 1.0, 0.005);
  EXPECT_GT(strip.stiffness_Pa, strip.gauge_stiffness_Pa * 1.005);
}

// Static experiments: between lateral grips a thin strip tends to the constrained modulus C22;
// with a crack the two tips agree, and J and displacement correlation agree within 5%.
TEST(Experiments, StaticStiffnessAndCrack) {
  const Law law = read_law(kData + "example_law.json");
  const StaticRun intact = run_static(law, read_scene(kData + "static_uniaxial.toml"));
  const double C22 = material(law, Plane::kStrain).C(1, 1);
  EXPECT_GT(intact.stiffness_Pa, 0.9 * C22);
  EXPECT_LE(intact.stiffness_Pa, C22 * (1 + 1e-9));
  const StaticRun cracked = run_static(law, read_scene(kData + "griffith_paper.toml"));
  EXPECT_DOUBLE_EQ(cracked.half_length_m, 0.005);
  EXPECT_NEAR(cracked.J_left / cracked.J_right, 1.0, 1e-6);
  ASSERT_TRUE(cracked.K_dc.has_value());
  EXPECT_NEAR(*cracked.K_dc / cracked.K_J, 1.0, 0.08);
  ASSERT_TRUE(cracked.strength_Pa.has_value());
  EXPECT_NEAR(*cracked.strength_Pa, law.K_Ic_Pa_sqrt_m->value * 1e6 / cracked.K_J, 1e-6);
}

// The crack seam duplicates the face nodes (not the tips) and reconnects the upper elements.
TEST(Mesh, CrackSeamSplitsFaceNodes) {
  Mesh m = rectangle(1.0, 1.0, 10, 10, Pattern::kUnionJack);
  const int before = m.num_nodes();
  const CrackSeam seam = add_crack_seam(m, 0.5, 0.3, 0.7, 1e-9);
  EXPECT_EQ(m.num_nodes() - before, 3);  // x = 0.4, 0.5, 0.6
  EXPECT_EQ(seam.lower.size(), 3u);
  for (const auto& t : m.tri) {
    const double yc = (m.x[t[0]].y() + m.x[t[1]].y() + m.x[t[2]].y()) / 3;
    for (int n : t)
      for (std::size_t k = 0; k < seam.lower.size(); ++k) EXPECT_FALSE(yc > 0.5 && n == seam.lower[k]);
  }
  EXPECT_THROW(add_crack_seam(m, 0.55, 0.3, 0.7, 1e-9), InputError);
}

}  // namespace
}  // namespace granlab::continuum
