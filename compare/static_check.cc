#include "compare/static_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "calibrate/orthotropic_fit.h"
#include "compare/common.h"
#include "continuum/experiments.h"
#include "continuum/scene.h"
#include "core/data_dir.h"
#include "core/elastic.h"
#include "dem/labs/uniaxial.h"

namespace granlab::compare {

namespace {

using nlohmann::json;

// The continuum's grip stiffness of a W x H block between the grips.
continuum::StaticRun grip_run(const Law& l, double W, double H) {
  const int nx = int(std::lround(W / kElementSize_m)), ny = std::max(4, int(std::lround(H / kElementSize_m)));
  return continuum::run_static(l, continuum::read_scene(data_path("continuum/static_uniaxial.toml"),
                                                        {continuum::real_override("geometry.width_m", W),
                                                         continuum::real_override("geometry.height_m", H),
                                                         continuum::integer_override("geometry.nx", nx),
                                                         continuum::integer_override("geometry.ny", ny)}));
}

// The extensometer reading (dem/labs/uniaxial.h): the strain between the quarter-height bands,
// from the same continuum runs as the grip stiffness.
json gauge(const dem::UniaxialResult& dem_run, const continuum::StaticRun& c, const continuum::StaticRun& co) {
  const double dem_Pa = dem_run.gauge_stiffness_Pa;
  return json{{"dem_Pa", dem_Pa}, {"continuum_Pa", c.gauge_stiffness_Pa},
              {"relative_error", rel(c.gauge_stiffness_Pa, dem_Pa)}, {"gauge_length_m", dem_run.gauge_length_m},
              {"orthotropic_law", {{"continuum_Pa", co.gauge_stiffness_Pa},
                                   {"relative_error", rel(co.gauge_stiffness_Pa, dem_Pa)}}}};
}

// For reference beside the stiffness: the law's E, its plane-strain E' and its uniaxial-strain
// modulus M (core/elastic.h).
json moduli(const Law& l) {
  const double E = l.E_Pa->value, nu = l.nu->value;
  return json{{"law_E_Pa", E}, {"law_nu", nu}, {"law_plane_strain_E_prime_Pa", elastic::plane_strain_modulus(E, nu)},
              {"law_uniaxial_strain_M_Pa", elastic::uniaxial_strain_modulus(E, nu)}};
}

// The same test across the deposition direction: the sample turned by -90 degrees
// ((x, y) -> (y, -x): the right wall becomes the base), gripped at its side columns. An
// isotropic law predicts both directions; if the DEM/continuum ratio differs between them,
// the fabric is anisotropic and no isotropic law can carry both. Puts "horizontal" into j
// (`co`: the orthotropic law's stiffness along), or says it is skipped.
void compare_across(const WaveLaws& laws, const Law& ortho_law, const dem::World& w, const dem::UniaxialResult& u,
                    double co, json& j) {
  const dem::World r = dem::turned_sample(w);
  const double rw = r.box_width_m;
  // Base grip: the turned sample's base (the lowest disk of each column); top grip: the highest.
  const dem::Grips grips = dem::across_grips(r);
  const dem::UniaxialResult uh = dem::uniaxial_stiffness(r, grips.bottom, grips.top, rw);
  if (!uh.ok) {
    std::fprintf(stderr, "  across the deposition direction: the turned network is singular under its side grips; skipped\n");
    return;
  }
  const continuum::StaticRun run_h = grip_run(laws.main, rw, uh.grip_height_m);
  const continuum::StaticRun run_ho = grip_run(calibrate::turned(ortho_law), rw, uh.grip_height_m);
  const double ch = run_h.stiffness_Pa, cho = run_ho.stiffness_Pa;
  const double cha = grip_run(laws.arrival, rw, uh.grip_height_m).stiffness_Pa;
  j["horizontal"] = {{"dem_Pa", uh.stiffness_Pa}, {"continuum_Pa", ch}, {"relative_error", rel(ch, uh.stiffness_Pa)},
                     {"arrival_law", {{"continuum_Pa", cha}, {"relative_error", rel(cha, uh.stiffness_Pa)}}},
                     {"orthotropic_law", {{"continuum_Pa", cho}, {"relative_error", rel(cho, uh.stiffness_Pa)},
                                          {"horizontal_over_vertical", cho / co}}},
                     {"gauge", gauge(uh, run_h, run_ho)},
                     {"grip_height_m", uh.grip_height_m}, {"width_m", rw}, {"n_bottom", uh.n_bottom}, {"n_top", uh.n_top},
                     {"dem_horizontal_over_vertical", uh.stiffness_Pa / u.stiffness_Pa}};
  const json& g = j["horizontal"]["gauge"];
  const json& gv = j["gauge"];
  std::fprintf(stderr,
               "  gauge (quarter-height bands): along DEM %.4g Pa, continuum %+.1f %%, orthotropic %+.1f %%; across DEM "
               "%.4g Pa, continuum %+.1f %%, orthotropic %+.1f %%\n",
               gv["dem_Pa"].get<double>(), 100 * gv["relative_error"].get<double>(),
               100 * gv["orthotropic_law"]["relative_error"].get<double>(), g["dem_Pa"].get<double>(),
               100 * g["relative_error"].get<double>(), 100 * g["orthotropic_law"]["relative_error"].get<double>());
  std::fprintf(stderr,
               "  across the deposition direction: DEM %.4g Pa, continuum %.4g Pa (%+.1f %%; orthotropic law %.4g Pa, "
               "%+.1f %%); %zu + %zu grip disks\n",
               uh.stiffness_Pa, ch, 100 * rel(ch, uh.stiffness_Pa), cho, 100 * rel(cho, uh.stiffness_Pa), uh.n_bottom,
               uh.n_top);
}

}  // namespace

json compare_static(const WaveLaws& laws, const Law& ortho_law, const dem::WaveLabResult& d) {
  const dem::World& w = d.world;
  // Top grip: the highest disk of each of as many columns as the bottom grip has disks.
  const dem::Grips g = dem::along_grips(w, d.width_m);
  const dem::UniaxialResult u = dem::uniaxial_stiffness(w, g.bottom, g.top, d.width_m);
  if (!u.ok) throw std::runtime_error("compare: the wave sample's network is singular under grip loading");
  const continuum::StaticRun run = grip_run(laws.main, d.width_m, u.grip_height_m);
  const continuum::StaticRun run_o = grip_run(ortho_law, d.width_m, u.grip_height_m);
  const double c = run.stiffness_Pa, co = run_o.stiffness_Pa;
  const double c0 = grip_run(laws.plane, d.width_m, u.grip_height_m).stiffness_Pa;
  const double ca = grip_run(laws.arrival, d.width_m, u.grip_height_m).stiffness_Pa;
  json j = {{"dem_Pa", u.stiffness_Pa},
            {"continuum_Pa", c},
            {"relative_error", rel(c, u.stiffness_Pa)},
            {"plane_wave_law", {{"continuum_Pa", c0}, {"relative_error", rel(c0, u.stiffness_Pa)}}},
            {"arrival_law", {{"continuum_Pa", ca}, {"relative_error", rel(ca, u.stiffness_Pa)}}},
            {"orthotropic_law", {{"continuum_Pa", co}, {"relative_error", rel(co, u.stiffness_Pa)}}},
            {"grip_height_m", u.grip_height_m},
            {"width_m", u.width_m},
            {"n_bottom", u.n_bottom},
            {"n_top", u.n_top},
            {"method", "DEM: one linear solve of the bonded network (bottom grip fixed, top grip displaced, no "
                       "rotation); continuum: grip loading of the block between the grips' mean heights"}};
  j["gauge"] = gauge(u, run, run_o);
  j.update(moduli(laws.main));
  j["plane_wave_law"].update(moduli(laws.plane));
  j["arrival_law"].update(moduli(laws.arrival));
  compare_across(laws, ortho_law, w, u, co, j);
  std::fprintf(stderr,
               "  stiffness: DEM %.4g Pa, continuum %.4g Pa (%+.1f %%; orthotropic law %.4g Pa, %+.1f %%; arrival law %.4g Pa, "
               "%+.1f %%; plane-wave law %.4g Pa, %+.1f %%); H = %.2f mm, %zu + %zu grip disks\n",
               u.stiffness_Pa, c, 100 * rel(c, u.stiffness_Pa), co, 100 * rel(co, u.stiffness_Pa), ca,
               100 * rel(ca, u.stiffness_Pa), c0, 100 * rel(c0, u.stiffness_Pa), u.grip_height_m * 1e3, u.n_bottom,
               u.n_top);
  return j;
}

}  // namespace granlab::compare
