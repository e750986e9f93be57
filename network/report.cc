#include "network/report.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "dem/scene/build_world.h"
#include "dem/scene/scene_file.h"
#include "dem/labs/uniaxial.h"
#include "dem/labs/wave_lab.h"

namespace granlab::network {

using nlohmann::json;

namespace {

// area_m2 is the area C is averaged over, the inside particles' cells (docs/physics.md
// section 10.1); rectangle_area_m2 the rectangle's, which only picks the particles.
json window_json(const WindowNetwork& n) {
  return json{{"x0_m", n.window.x0}, {"x1_m", n.window.x1}, {"y0_m", n.window.y0}, {"y1_m", n.window.y1},
              {"area_m2", n.area_m2}, {"rectangle_area_m2", n.window_area_m2},
              {"box_m", {{"x0_m", n.box.x0}, {"x1_m", n.box.x1}, {"y0_m", n.box.y0}, {"y1_m", n.box.y1}}}};
}

json matrix_json(const Eigen::Matrix3d& C) {
  return json::array({json::array({C(0, 0), C(0, 1), C(0, 2)}), json::array({C(1, 0), C(1, 1), C(1, 2)}),
                      json::array({C(2, 0), C(2, 1), C(2, 2)})});
}

json gauge_json(const dem::UniaxialResult& u) {
  if (!u.ok) return nullptr;
  return json{{"stiffness_Pa", u.stiffness_Pa},
              {"gauge_stiffness_Pa", u.gauge_stiffness_Pa > 0 ? json(u.gauge_stiffness_Pa) : json(nullptr)},
              {"grip_height_m", u.grip_height_m}, {"width_m", u.width_m}};
}

// The static DEM uniaxial test along the deposition (grips: the driven base and the highest
// disk of as many columns) and across it (dem::turned_sample, gripped as compare's static
// check grips it), on the whole sample.
json dem_uniaxial(const dem::World& w) {
  if (w.drives.empty()) return nullptr;
  const dem::Grips g = dem::along_grips(w, w.box_width_m);
  const dem::UniaxialResult along = dem::uniaxial_stiffness(w, g.bottom, g.top, w.box_width_m);
  const dem::World r = dem::turned_sample(w);
  const dem::Grips gr = dem::across_grips(r);
  const dem::UniaxialResult across = dem::uniaxial_stiffness(r, gr.bottom, gr.top, r.box_width_m);
  return json{{"along_y", gauge_json(along)}, {"across_x", gauge_json(across)}};
}

double ratio_or_null_guard(double v, double ref, double scale) {
  return std::abs(ref) > 1e-9 * scale ? v / ref : NAN;
}

}  // namespace

void check_window_kind(const std::string& kind) {
  if (kind != "bulk" && kind != "full")
    throw InputError("--window: '" + kind + "' is not a window; allowed: \"bulk\", \"full\"");
}

dem::Window sample_window(const dem::World& w, const std::string& kind) {
  check_window_kind(kind);
  if (kind == "bulk") return dem::bulk_window(w.p, w.box_width_m);
  double top = 0.0;
  for (std::size_t k = 0; k < w.p.size(); ++k) top = std::max(top, w.p.y[k] + w.p.r[k]);
  return {0.0, w.box_width_m, 0.0, top};
}

json estimate_json(const Eigen::Matrix3d& C, double rho, const Eigen::Matrix3d* exact) {
  const UniaxialModuli m = uniaxial_moduli(C);
  json j = {{"C11_Pa", C(0, 0)}, {"C22_Pa", C(1, 1)}, {"C12_Pa", C(0, 1)}, {"C66_Pa", C(2, 2)},
            {"C16_Pa", C(0, 2)}, {"C26_Pa", C(1, 2)}, {"C_Pa", matrix_json(C)},
            {"E_x_Pa", m.E_x_Pa}, {"E_y_Pa", m.E_y_Pa}, {"nu_xy", m.nu_xy}, {"nu_yx", m.nu_yx},
            {"c_l_y_m_s", std::sqrt(C(1, 1) / rho)}, {"c_l_x_m_s", std::sqrt(C(0, 0) / rho)},
            {"c_s_m_s", std::sqrt(C(2, 2) / rho)}};
  if (exact) {
    const Eigen::Matrix3d& X = *exact;
    const double scale = X.diagonal().cwiseAbs().maxCoeff();
    json r;
    const char* names[4] = {"C11", "C22", "C12", "C66"};
    const int rows[4] = {0, 1, 0, 2}, cols[4] = {0, 1, 1, 2};
    for (int k = 0; k < 4; ++k) {
      const double q = ratio_or_null_guard(C(rows[k], cols[k]), X(rows[k], cols[k]), scale);
      r[names[k]] = std::isnan(q) ? json(nullptr) : json(q);
    }
    r["E_x"] = m.E_x_Pa / uniaxial_moduli(X).E_x_Pa;
    r["E_y"] = m.E_y_Pa / uniaxial_moduli(X).E_y_Pa;
    j["over_exact"] = r;
  }
  return j;
}

NetworkReport network_report(const std::string& scene, const std::vector<std::string>& sets,
                             const std::string& window_kind, bool uniaxial) {
  check_window_kind(window_kind);  // before the sample is built: a bad name costs nothing
  const dem::Scene sc = dem::load_scene(scene, sets);
  const dem::World w = dem::build_world(sc);
  const dem::Window win = sample_window(w, window_kind);
  NetworkReport out;
  // bulk: the material, the surface's cells left out; full: the sample as a body, its
  // surface cells closed by the box (docs/physics.md section 10.1).
  const SurfaceCells surface = window_kind == "full" ? SurfaceCells::kCloseByBox : SurfaceCells::kLeaveOut;
  out.estimates = effective_elastic(w.p, w.bonds, win, sample_window(w, "full"), surface);
  const ElasticEstimates& e = out.estimates;
  const WindowNetwork& n = e.net;
  // The density over the same cells as C, so that sqrt(C / rho) is the homogenised medium's
  // long-wave speed (on a lattice: rho pi R^2 over the unit cell); the rectangle's porosity,
  // the wave laboratory's bulk measure, is kept beside it.
  const double porosity = dem::window_porosity(w.p, win);
  const double porosity_cells = 1.0 - n.solid_area_m2 / n.area_m2;
  out.rho_bulk_kg_m3 = sc.density_kg_m3 * (1.0 - porosity_cells);
  const double rho = out.rho_bulk_kg_m3;
  out.json = {{"scene", scene},
              {"window", window_kind},
              {"window_m", window_json(n)},
              {"n_particles", w.p.size()},
              {"n_bonds", w.bonds.count_intact()},
              {"n_inside", n.n_inside},
              {"n_boundary", n.n_boundary},
              {"n_free", n.n_free},
              {"n_floating", n.n_floating},
              {"n_bonds_inside", n.n_bonds_inside},
              {"weighted_bonds", n.weighted_bonds},
              {"coordination", n.coordination},
              {"n_on_box", n.n_on_box},
              {"porosity_window", porosity},
              {"porosity_cells", porosity_cells},
              {"rho_bulk_kg_m3", rho},
              {"rho_window_kg_m3", sc.density_kg_m3 * (1.0 - porosity)},
              {"ritz_rank", e.ritz_rank},
              {"exact_residual", e.exact_residual}};
  out.json["affine"] = estimate_json(e.affine, rho, &e.exact);
  out.json["local"] = estimate_json(e.local, rho, &e.exact);
  out.json["ritz"] = estimate_json(e.ritz, rho, &e.exact);
  out.json["exact"] = estimate_json(e.exact, rho, nullptr);
  out.json["dem_uniaxial"] = uniaxial ? dem_uniaxial(w) : json(nullptr);
  return out;
}

}  // namespace granlab::network
