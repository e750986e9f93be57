// The wave laboratory (docs/physics.md section 6.1): dimensional scaling, conservation of the
// ringing, reproducible samples, and the estimators on a lattice with known speeds.
#include "dem/scene/build_world.h"
#include "dem/labs/wave_lab.h"
#include "core/data_dir.h"

#include "dem/bond_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include "tests/temp_dir.h"

using namespace granlab::dem;

namespace {
const std::string kPaper = granlab::data_path("scenes/paper_wave.toml");
const std::string kLattice = granlab::data_path("scenes/lattice_wave.toml");
}  // namespace

TEST(WaveLab, HalvingTheBondModulusDividesTheResonantSpeedsBySqrt2) {
  // In a linear undamped model, halving E_b stretches time by sqrt 2: the resonant period
  // (spectrum) follows exactly up to the record's sampling; the arrival estimate drifts
  // because the drive lasts a fixed time (reported, bounded loosely).
  const WaveLabResult a = run_wave_lab(load_scene(kPaper));
  const WaveLabResult b = run_wave_lab(load_scene(kPaper, {"bond.E_Pa=10e9"}));
  EXPECT_NEAR(a.p.speeds.spectrum_m_s / b.p.speeds.spectrum_m_s / std::sqrt(2.0), 1.0, 5e-3);
  EXPECT_NEAR(a.s.speeds.spectrum_m_s / b.s.speeds.spectrum_m_s / std::sqrt(2.0), 1.0, 5e-3);
  EXPECT_NEAR(a.spectral.E_over_rho_m2_s2 / 20e9 / (b.spectral.E_over_rho_m2_s2 / 10e9), 1.0, 1e-2);
  EXPECT_NEAR(a.physical.c_l_m_s / b.physical.c_l_m_s / std::sqrt(2.0), 1.0, 0.03);
  EXPECT_NEAR(a.physical.c_s_m_s / b.physical.c_s_m_s / std::sqrt(2.0), 1.0, 0.03);
  EXPECT_EQ(a.n_bonds, b.n_bonds);  // the same sample
}

TEST(WaveLab, RingingDoesNotDecay) {
  // No damping: after the drive stops, the shadow energy of velocity Verlet is conserved.
  const WaveLabResult r = run_wave_lab(load_scene(kPaper));
  EXPECT_LT(r.p.shadow_drift, 1e-5);
  EXPECT_LT(r.s.shadow_drift, 1e-5);
}

TEST(WaveLab, TheSameSceneGivesTheSameSampleBitForBit) {
  const WaveLabResult a = run_wave_lab(load_scene(kPaper));
  const WaveLabResult b = run_wave_lab(load_scene(kPaper));
  ASSERT_EQ(a.world.p.size(), b.world.p.size());
  for (std::size_t k = 0; k < a.world.p.size(); ++k) {
    EXPECT_EQ(a.world.p.x[k], b.world.p.x[k]);
    EXPECT_EQ(a.world.p.y[k], b.world.p.y[k]);
  }
  EXPECT_EQ(a.physical.c_l_m_s, b.physical.c_l_m_s);
  // A different seed gives a different packing.
  const WaveLabResult c = run_wave_lab(load_scene(kPaper, {"sample.deposit.seed=2"}));
  EXPECT_NE(a.world.p.x[100], c.world.p.x[100]);
}

TEST(WaveLab, NoTwoDisksTouchInTheDepositedSample) {
  const WaveLabResult r = run_wave_lab(load_scene(kPaper));
  double min_gap = HUGE_VAL;
  const Particles& p = r.world.p;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      min_gap = std::min(min_gap, std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]) - p.r[i] - p.r[j]);
  EXPECT_GT(min_gap, 0.0);
  EXPECT_GT(r.porosity, 0.1);
  EXPECT_LT(r.porosity, 0.6);
}

TEST(WaveLab, EstimatorsRecoverTheLatticeSpeeds) {
  const WaveLabResult r = run_wave_lab(load_scene(kLattice));
  const Bonds& b = r.world.bonds;
  const double s = b.d0[0], m = r.world.p.m[0], R = r.world.p.r[0];
  const double c_p = s * std::sqrt(b.kn[0] / m), c_s = R * std::sqrt(2.0 * b.ks[0] / m);
  // Long-wave speeds of the square lattice (derived in lattice_wave_test.cc). The resonant
  // period (spectrum, 4L/T) recovers them within 2 % (the free sides of a 300 x 30 block and
  // the record length). The arrival regression lags by about 4 % on a lattice: a dispersed
  // front overshoots, so the half-height of its first peak falls ever further behind the
  // front's midpoint (the lag grows as distance^(1/3)); 5 % bounds that known bias.
  EXPECT_NEAR(r.p.speeds.spectrum_m_s / c_p, 1.0, 0.02);
  EXPECT_NEAR(r.s.speeds.spectrum_m_s / c_s, 1.0, 0.02);
  EXPECT_NEAR(r.p.speeds.arrival_m_s / c_p, 1.0, 0.05);
  EXPECT_NEAR(r.s.speeds.arrival_m_s / c_s, 1.0, 0.05);
}

TEST(WaveLab, ArrivalLagIsDispersionAndFallsWithHeight) {
  // The arrival lag above is the lattice's dispersion, not a bias of the regression: it
  // grows more slowly than the distance travelled, so its share of the travel time falls as
  // the column grows. Twice as tall (60 rows; the record just long enough for the front to
  // reach the top), the arrival regression recovers both long-wave speeds within 2 %, and
  // its error is below 0.6 of the 30-row error for each wave.
  auto lab = [&](int rows, std::vector<std::string> more) {
    more.push_back("sample.lattice.rows=" + std::to_string(rows));
    return run_wave_lab(load_scene(kLattice, more));
  };
  const WaveLabResult r30 = lab(30, {}), r60 = lab(60, {"time.duration_s=5e-5"});
  const Bonds& b = r30.world.bonds;
  const double s = b.d0[0], m = r30.world.p.m[0], R = r30.world.p.r[0];
  const double c_p = s * std::sqrt(b.kn[0] / m), c_s = R * std::sqrt(2.0 * b.ks[0] / m);
  const double ep30 = std::abs(r30.p.speeds.arrival_m_s / c_p - 1), es30 = std::abs(r30.s.speeds.arrival_m_s / c_s - 1);
  const double ep60 = std::abs(r60.p.speeds.arrival_m_s / c_p - 1), es60 = std::abs(r60.s.speeds.arrival_m_s / c_s - 1);
  std::printf("arrival error: P %.2f %% (30 rows) -> %.2f %% (60 rows), S %.2f %% -> %.2f %%\n", 100 * ep30, 100 * ep60,
              100 * es30, 100 * es60);
  EXPECT_LT(ep60, 0.02);
  EXPECT_LT(es60, 0.02);
  EXPECT_LT(ep60, 0.6 * ep30);
  EXPECT_LT(es60, 0.6 * es30);
}

TEST(WaveLab, Table1DirectionsOfChangeAreThePapers) {
  // Test 3 against 2: more bonds stiffen; 4 against 3: a larger initial crack softens;
  // 5 and 6 (bond Poisson's ratio 0.05 and 0.45) within 5 % of test 1. Physical speeds.
  auto lab = [&](std::vector<std::string> sets) { return run_wave_lab(load_scene(kPaper, sets)); };
  const WaveLabResult t1 = lab({}), t2 = lab({"bond.E_Pa=10e9"});
  const WaveLabResult t3 = lab({"bond.E_Pa=10e9", "bond.bonding_gap_m=0.5e-3"});
  const WaveLabResult t4 = lab({"bond.E_Pa=10e9", "bond.bonding_gap_m=0.5e-3", "bond.beta=0.1"});
  const WaveLabResult t5 = lab({"bond.nu=0.05"}), t6 = lab({"bond.nu=0.45"});
  EXPECT_GT(t3.n_bonds, t2.n_bonds);
  EXPECT_GT(t3.physical.c_l_m_s, t2.physical.c_l_m_s);
  EXPECT_GT(t3.physical.c_s_m_s, t2.physical.c_s_m_s);
  EXPECT_LT(t4.physical.c_l_m_s, t3.physical.c_l_m_s);
  EXPECT_LT(t4.physical.c_s_m_s, t3.physical.c_s_m_s);
  for (const WaveLabResult* t : {&t5, &t6}) {
    EXPECT_NEAR(t->physical.c_l_m_s / t1.physical.c_l_m_s, 1.0, 0.05);
    EXPECT_NEAR(t->physical.c_s_m_s / t1.physical.c_s_m_s, 1.0, 0.05);
  }
}

TEST(WaveLab, CachedSampleIsTheFreshSampleBitForBit) {
  namespace fs = std::filesystem;
  const fs::path dir = granlab::testing::test_dir().path() / "cache";
  fs::remove_all(dir);
  const Scene sc = load_scene(kPaper);
  setenv("GRANLAB_CACHE_DIR", "off", 1);
  const World fresh = build_world(sc);
  setenv("GRANLAB_CACHE_DIR", dir.c_str(), 1);
  const World first = build_world(sc);  // deposits and writes the cache
  ASSERT_FALSE(fs::is_empty(dir));
  const World cached = build_world(sc);  // reads it
  unsetenv("GRANLAB_CACHE_DIR");
  ASSERT_EQ(fresh.p.size(), cached.p.size());
  for (std::size_t k = 0; k < fresh.p.size(); ++k) {
    EXPECT_EQ(fresh.p.x[k], cached.p.x[k]);
    EXPECT_EQ(fresh.p.y[k], cached.p.y[k]);
    EXPECT_EQ(fresh.p.m[k], cached.p.m[k]);
  }
  EXPECT_EQ(fresh.bonds.size(), cached.bonds.size());
  EXPECT_EQ(fresh.porosity, cached.porosity);
  fs::remove_all(dir);
}

// The sample turned across the deposition direction (turned_sample): the bonds turn with it,
// so it is unstrained (were the bond-line angles left unturned, every bond would read a
// relative rotation of pi/2), and its base is the turned wall's row of disks.
TEST(WaveLab, TurnedSampleIsUnstrainedAndStandsOnTheTurnedWall) {
  const Scene sc = load_scene(kPaper);
  const WaveLabResult r = run_wave_lab(sc);
  const World t = turned_sample(r.world);
  ASSERT_EQ(t.p.size(), r.world.p.size());
  ASSERT_EQ(t.bonds.count_intact(), r.world.bonds.count_intact());
  const double R = sc.radius_m;
  for (std::size_t k = 0; k < t.bonds.size(); ++k) {
    const BondStrain e = bond_strain(t.p, t.bonds, k);
    ASSERT_LT(std::abs(e.u_n) + std::abs(e.u_s), 1e-12 * R) << k;
    ASSERT_LT(std::abs(e.dpsi), 1e-12) << k;
  }
  // Its strain energy is round-off: below that of every bond stretched by 1e-9 R.
  double U_ref = 0;
  for (std::size_t k = 0; k < t.bonds.size(); ++k) U_ref += 0.5 * t.bonds.kn[k] * 1e-18 * R * R;
  EXPECT_LT(bond_energy(t.p, t.bonds), U_ref);
  // The base: one disk per 2 R column of the turned width (the box's height), the lowest of
  // each; at least half of them rest on the turned wall (the deposit's right wall, gap below
  // the deposition's inflation: the others sit in columns whose wall-side disk is missing).
  const std::vector<std::int32_t>& base = t.groups.at(t.drives.at(0).group).members;
  double x1 = 0;
  for (std::size_t k = 0; k < t.p.size(); ++k) x1 = std::max(x1, t.p.x[k] + t.p.r[k]);
  EXPECT_NEAR(double(base.size()), std::round(x1 / (2 * R)), 1.0);
  std::size_t on_wall = 0;
  for (int k : base) {
    EXPECT_EQ(t.p.inv_m[k], 0.0);
    if (t.p.y[k] - t.p.r[k] < sc.deposit.inflate_m) ++on_wall;
  }
  EXPECT_GE(on_wall, base.size() / 2);
  std::size_t kinematic = 0;
  for (std::size_t k = 0; k < t.p.size(); ++k) kinematic += t.p.inv_m[k] == 0.0;
  EXPECT_EQ(kinematic, base.size());  // the old base moves freely again
  // The wave tests run on it: the P front crosses it, the ringing is undamped.
  const WaveLabResult h = run_wave_tests(t, sc);
  EXPECT_TRUE(h.p.speeds.spectrum_valid && h.s.speeds.spectrum_valid);
  EXPECT_LT(h.p.shadow_drift, 1e-5);
  std::printf("along: c_l %.0f c_s %.0f (spectrum), %.0f %.0f (arrival); across: c_l %.0f c_s %.0f (spectrum), %.0f %.0f "
              "(arrival)\n",
              r.p.speeds.spectrum_m_s, r.s.speeds.spectrum_m_s, r.p.speeds.arrival_m_s, r.s.speeds.arrival_m_s,
              h.p.speeds.spectrum_m_s, h.s.speeds.spectrum_m_s, h.p.speeds.arrival_m_s, h.s.speeds.arrival_m_s);
}
