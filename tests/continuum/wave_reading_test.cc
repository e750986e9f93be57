// The shared arrival estimator (analysis/) on continuum records: where the wave is a plane
// wave (a long strip, lateral rollers) it reads the plane-wave speed; the departures on the
// DEM's free-sided block come from the geometry, not from the estimator or the solver.
#include <gtest/gtest.h>

#include "analysis/wave_estimators.h"
#include "core/data_dir.h"
#include "continuum/experiments.h"
#include "continuum/scene.h"

namespace granlab::continuum {
namespace {

const std::string kData = granlab::data_path("continuum/");

// A 4 x 96 mm strip, 0.25 mm cells (ny a multiple of the six bands), rollers on the sides,
// a 2 us drive, recorded until the front has crossed it once and a half.
TEST(WaveReading, ArrivalEstimatorReadsPlaneWaveSpeedsOnALongStrip) {
  const Law law = read_law(kData + "example_law.json");
  for (const char* kind : {"wave_p", "wave_s"}) {
    const bool p = std::string(kind) == "wave_p";
    const double c = p ? p_speed_y(material(law, Plane::kStrain)) : s_speed(material(law, Plane::kStrain));
    const Scene s = read_scene(kData + "wave_p.toml",
                               {std::string("experiment.kind=") + kind, "drive.lateral=roller", "geometry.width_m=0.004",
                                "geometry.height_m=0.096", "geometry.nx=16", "geometry.ny=384", "drive.duration_s=2e-6",
                                "time.duration_s=" + std::to_string(1.5 * 0.096 / c), "time.sample_every=1"});
    const WaveRun w = run_wave(law, s);
    const analysis::WaveSpeeds e = analysis::estimate_wave_speeds(w.record);
    std::printf("%s: arrival %.2f m/s, plane wave %.2f m/s (%+.3f %%)\n", kind, e.arrival_m_s, c, 100 * (e.arrival_m_s / c - 1));
    ASSERT_TRUE(e.arrival_valid) << kind;
    EXPECT_NEAR(e.arrival_m_s / c, 1.0, 0.01) << kind;
  }
}

}  // namespace
}  // namespace granlab::continuum
