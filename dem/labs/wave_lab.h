// The wave-speed laboratory (docs/physics.md section 6.1; the paper's Figs. 2-4 and Table 1).
// P test: the driven group moves down for a short time, then stops; S test: the same,
// sideways. Six horizontal regions record their mean vertical (P) or horizontal (S)
// velocity; the shared estimators (analysis/) turn the records into speeds.
//
// Conventions: the physical speeds c_l, c_s are the arrival-time regressions (the speed at
// which a pulse crosses the sample); the spectrum estimator 4L/T and the paper's cycle
// count 2 L cycles / time are reported beside them. Macroscopic constants (paper Eqs. 2-3 in
// core/elastic.h, isotropic, read as plane strain):
//     nu    = (c_l^2 - 2 c_s^2) / (2 (c_l^2 - c_s^2)),   E / rho = 2 c_s^2 (1 + nu),
// with rho_bulk = rho (1 - porosity_2d) and E = (E / rho) rho_bulk.
#pragma once
#include <string>

#include "analysis/wave_estimators.h"
#include "dem/scene/scene_file.h"
#include "dem/simulation.h"

namespace granlab::dem {

struct WaveTest {
  RunResult run;
  analysis::WaveRecord record;
  analysis::WaveSpeeds speeds;
  double shadow_drift = 0;  // max relative change of the shadow energy after the drive stops
};

struct ElasticFromSpeeds {
  double c_l_m_s = 0, c_s_m_s = 0, nu = 0, E_over_rho_m2_s2 = 0;
};
ElasticFromSpeeds elastic_from_speeds(double c_l, double c_s);

struct WaveLabResult {
  std::size_t n_particles = 0, n_bonds = 0;
  double porosity = 0, height_m = 0, width_m = 0, length_m = 0, coordination = 0;
  double porosity_bulk = 0;  // inside a window clear of walls, floor and free surface (dem/porosity.h); NaN unless deposited
  std::vector<double> porosity_profile;  // 4 mm slabs from the floor up (dem/porosity.h); empty unless deposited
  double rho_bulk_kg_m3 = 0;
  double dt_s = 0, dt_stable_s = 0;
  std::string stable_method;
  std::size_t steps = 0;
  WaveTest p, s;
  ElasticFromSpeeds physical;  // from the arrival speeds
  ElasticFromSpeeds spectral;  // from 4L/T
  ElasticFromSpeeds paper;     // the paper's convention (cycle counts)
  double E_Pa = 0;             // physical E/rho times rho_bulk
  double wall_s = 0;
  World world;                 // the sample as tested (for figures)
  RegionProbe regions;
};

// Builds the sample from the scene and runs both tests on it. The scene's drive gives the
// speed and duration; its direction is set by the test. Contacts, damping, gravity and
// crack growth are switched off whatever the scene says (a wave test needs none of them).
// With `frames` (a path stem F), each test writes ParaView frames (dem/scene/frames.h) to F_p.xmf
// and F_s.xmf, a frame every scene.frame_every steps.
WaveLabResult run_wave_lab(const Scene& scene, bool progress = false, const std::string& frames = "");

// Both tests on a sample already built (its first drive's group is the driven base), with
// the scene's drive, time and material settings: what run_wave_lab runs after build_world.
WaveLabResult run_wave_tests(World w, const Scene& scene, bool progress = false, const std::string& frames = "");

// The sample turned by -90 degrees, (x, y) -> (y, -x), shifted onto x, y >= 0: the box's
// right wall becomes the base and the deposition direction horizontal, so the same tests
// probe the fabric across the deposition. The bonds turn with it (bond-line angles by
// -pi/2, directions likewise), so the turned sample is at rest and unstressed. The first
// drive's group becomes the lowest disk of each column of width 2 r_max (the turned wall's
// row); the other groups are dropped. box_width_m is the turned width.
World turned_sample(const World& w);

}  // namespace granlab::dem
