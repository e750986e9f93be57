#include "continuum/experiments.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "continuum/fracture.h"
#include "continuum/frames.h"
#include "core/errors.h"

namespace granlab::continuum {

namespace {

double slope_through(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) sx += x[k], sy += y[k], sxx += x[k] * x[k], sxy += x[k] * y[k];
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}


// `count` equal horizontal bands between the base and the lowest point of the top, each
// averaging the velocity component of the nodes in it (the driven base excluded).
std::vector<RegionProbe> region_bands(const Mesh& mesh, const Scene& s, const std::vector<char>& driven, int component,
                                      double tol) {
  double top_min = INFINITY;
  for (int n : top_nodes(mesh, s.top_outline_m, tol)) top_min = std::min(top_min, mesh.x[n].y());
  std::vector<RegionProbe> bands(s.region_count);
  for (int b = 0; b < s.region_count; ++b) {
    const double lo = top_min * b / s.region_count, hi = top_min * (b + 1) / s.region_count;
    bands[b].component = component;
    bands[b].height_m = 0.5 * (lo + hi);
    for (int n = 0; n < mesh.num_nodes(); ++n)
      if (!driven[n] && mesh.x[n].y() >= lo - tol && (mesh.x[n].y() < hi - tol || b == s.region_count - 1)) bands[b].nodes.push_back(n);
    if (bands[b].nodes.empty()) throw InputError(s.file + ": region " + std::to_string(b) + " holds no nodes; raise geometry.ny");
  }
  return bands;
}

// The bands' histories as the estimators' record, and the front-arrival speed: the slope of
// band height on the time each band first reaches half the drive speed (or half its peak).
void record_bands(WaveRun& w, const History& h, const std::vector<RegionProbe>& bands, const Scene& s, double sign) {
  w.record.dt_s = h.sample_dt_s;
  w.record.length_m = s.height_m;
  w.record.drive_end_s = s.drive_duration_s;
  std::vector<double> heights, times;
  w.record.drive_sign = sign;
  for (int b = 0; b < s.region_count; ++b) {
    w.record.region_height_m.push_back(bands[b].height_m);
    w.record.velocity.push_back(h.region[b]);
    double peak = 0.0;
    for (double x : h.region[b]) peak = std::max(peak, sign * x);
    const double level = 0.5 * std::min(s.drive_velocity_m_s, peak);
    double t_arr = NAN;
    for (std::size_t k = 1; k < h.region[b].size() && level > 0; ++k)
      if (sign * h.region[b][k] >= level) {
        const double a = sign * h.region[b][k - 1], c = sign * h.region[b][k];
        t_arr = h.t_s[k - 1] + (level - a) / (c - a) * (h.t_s[k] - h.t_s[k - 1]);
        break;
      }
    w.front_arrival_s.push_back(t_arr);
    if (std::isfinite(t_arr)) heights.push_back(bands[b].height_m), times.push_back(t_arr);
  }
  w.front_m_s = times.size() >= 2 ? slope_through(times, heights) : NAN;
}

// A grip test is linear: scale the solution to the requested stress, and read the stiffness
// grip to grip and by the extensometer between the bands at a quarter and three quarters.
void read_grip(StaticRun& r, const Mesh& mesh, const ElasticOperator& elastic, Vec& u, const std::vector<int>& top,
               const Scene& s, double delta, bool cracked) {
  const double hy = s.height_m / s.ny, tol = 1e-6 * std::min(s.width_m / s.nx, hy);
  Vec f_int;
  elastic.internal_force(u, f_int);
  double reaction = 0.0;
  for (int n : top) reaction -= f_int[2 * n + 1];
  // Linear: scale the solution to the requested stress.
  const double scale = s.stress_Pa / (reaction / s.width_m);
  u *= scale;
  r.applied_stress_Pa = s.stress_Pa;
  r.applied_strain = delta * scale / s.height_m;
  r.stiffness_Pa = r.applied_stress_Pa / r.applied_strain;
  const int j1 = int(std::lround(0.25 * s.ny)), j2 = int(std::lround(0.75 * s.ny));
  double u1 = 0, u2 = 0;
  int n1 = 0, n2 = 0;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (std::abs(mesh.x[n].y() - j1 * hy) < tol) u1 += u[2 * n + 1], ++n1;
    if (std::abs(mesh.x[n].y() - j2 * hy) < tol) u2 += u[2 * n + 1], ++n2;
  }
  if (!cracked && n1 > 0 && n2 > 0 && j2 > j1)
    r.gauge_stiffness_Pa = r.applied_stress_Pa / ((u2 / n2 - u1 / n1) / ((j2 - j1) * hy));
}

// The crack tip: J on a ring of elements (radii in elements, kept inside the body and short of
//    the other tip), displacement correlation from 4 elements to the ring's outer radius.
void read_crack_tip(StaticRun& r, const Mesh& mesh, const ElasticOperator& elastic, const Vec& u, const CrackSeam& seam,
                    const PlaneElasticity& mat, const Scene& s, const Law& law) {
  const double h = s.width_m / s.nx;  // the element width
  const double room = std::min({0.5 * s.height_m, 2.0 * r.half_length_m, 0.5 * s.width_m - r.half_length_m});
  const double r_out = std::min(s.j_outer_elements * h, room), r_in = std::min(s.j_inner_elements * h, 0.5 * r_out);
  r.E_prime_Pa = crack_modulus_x(mat);
  r.J_right = j_integral(mesh, elastic, u, {mesh.x[seam.tip_right], {1, 0}}, r_in, r_out);
  r.J_left = j_integral(mesh, elastic, u, {mesh.x[seam.tip_left], {-1, 0}}, r_in, r_out);
  r.K_J = k_from_j(0.5 * (r.J_right + r.J_left), r.E_prime_Pa);
  try {
    r.K_dc = displacement_correlation(mesh, seam.lower, seam.upper, u, mesh.x[seam.tip_right], r.E_prime_Pa,
                                      std::min(4 * h, 0.5 * r.half_length_m), std::min(r.half_length_m, std::max(r_out, 8 * h)))
                 .K_Pa_sqrt_m;
  } catch (const InputError&) {
    r.K_dc.reset();  // too few face nodes: the J value stands alone
  }
  if (s.point_stress_m > 0)
    r.point_stress_Pa = opening_stress_at(mesh, elastic, u, mesh.x[seam.tip_right] + Eigen::Vector2d(s.point_stress_m, 0.0));
  const double pi = std::acos(-1.0);
  r.feddersen_K = r.applied_stress_Pa * std::sqrt(pi * r.half_length_m / std::cos(pi * r.half_length_m / s.width_m));
  if (law.K_Ic_Pa_sqrt_m) {
    // Linear elasticity: K_I is proportional to the load, so sigma_c = K_Ic sigma / K_I(sigma).
    r.strength_Pa = law.K_Ic_Pa_sqrt_m->value * r.applied_stress_Pa / r.K_J;
    if (r.K_dc && *r.K_dc > 0) r.strength_dc_Pa = law.K_Ic_Pa_sqrt_m->value * r.applied_stress_Pa / *r.K_dc;
  }
}

}  // namespace

WaveRun run_wave(const Law& law, const Scene& s, const std::string& frames_out) {
  // 1. Mesh and material.
  const Mesh mesh = block_under_outline(s.width_m, s.top_outline_m, s.nx, s.ny, s.pattern);
  const PlaneElasticity mat = material(law, s.plane);
  const ElasticOperator elastic(mesh, mat);
  WaveRun w;
  w.info = {mesh.num_nodes(), static_cast<int>(mesh.tri.size()), mat.description};
  const bool p_wave = s.experiment == Experiment::kWaveP;
  w.component = p_wave ? 1 : 0;
  w.expected_m_s = p_wave ? p_speed_y(mat) : s_speed(mat);

  // 2. Boundary: the base moves (down for P, +x for S) for the drive duration, then is held;
  //    the other base component is held; the sides free or on rollers; the top free.
  const double h_min = std::min(s.width_m / s.nx, s.height_m / s.ny), tol = 1e-6 * h_min;
  Boundary bc;
  VelocityDrive drive;
  drive.value_m_s = p_wave ? -s.drive_velocity_m_s : s.drive_velocity_m_s;
  drive.t_end_s = s.drive_duration_s;
  std::vector<char> driven(mesh.num_nodes(), 0);
  for (int n : bottom_nodes(mesh, tol)) {
    drive.dofs.push_back(2 * n + w.component);
    bc.fixed_dofs.push_back(2 * n + 1 - w.component);
    driven[n] = 1;
  }
  if (s.lateral_rollers)
    for (int n = 0; n < mesh.num_nodes(); ++n)
      if (!driven[n] && (mesh.x[n].x() < tol || mesh.x[n].x() > s.width_m - tol)) bc.fixed_dofs.push_back(2 * n + 1 - w.component);
  bc.drives.push_back(drive);
  ElasticDynamics op(elastic, bc, s.damping);

  // 3. Probes: `count` equal bands between the base and the lowest point of the top.
  const std::vector<RegionProbe> bands = region_bands(mesh, s, driven, w.component, tol);

  // 4. Run.
  w.stable_dt_s = elastic.stable_step();
  w.omega_power_dt_s = 2.0 / elastic.omega_max_power(100);
  w.dt_s = s.dt_fraction * w.stable_dt_s;
  RunOptions opt;
  opt.dt_s = w.dt_s;
  check_steps(std::ceil(s.duration_s / w.dt_s), w.dt_s, s.limits, s.file + ": the scene");
  opt.steps = static_cast<long>(std::ceil(s.duration_s / w.dt_s));
  opt.sample_every = s.sample_every;
  Vec u = Vec::Zero(mesh.num_dofs()), v = Vec::Zero(mesh.num_dofs());
  CentralDifference cd;
  std::unique_ptr<FrameWriter> frames;
  if (!frames_out.empty()) {
    frames = std::make_unique<FrameWriter>(frames_out, mesh);
    opt.frame_every = s.frame_every;
    opt.frame = [&](long step, double t, const Vec& uu, const Vec& vv) { frames->write(step, t, uu, vv, elastic); };
  }
  const History h = simulate(op, cd, u, v, opt, bands);
  if (frames) frames->commit();
  w.steps = h.steps;
  w.final_energy = h.energy.back();
  w.max_ledger_error = h.max_ledger_error;

  // 5. Record and the front-arrival speed.
  record_bands(w, h, bands, s, drive.value_m_s > 0 ? 1.0 : -1.0);
  return w;
}

StaticRun run_static(const Law& law, const Scene& s) {
  // 1. Mesh, with the crack seam (tension) at mid-height, tips snapped to grid columns.
  if (s.top_outline_m.size() != 2 || s.top_outline_m[0].y() != s.top_outline_m[1].y())
    throw InputError(s.file + ": key 'geometry.top_outline_m': static experiments need a flat top (give height_m only)");
  Mesh mesh = rectangle(s.width_m, s.height_m, s.nx, s.ny, s.pattern);
  const double hx = s.width_m / s.nx, tol = 1e-6 * std::min(hx, s.height_m / s.ny);
  StaticRun r;
  const bool cracked = s.experiment == Experiment::kTension && s.crack_half_length_m > 0;
  CrackSeam seam;
  if (cracked) {
    if (s.ny % 2 != 0) throw InputError(s.file + ": key 'geometry.ny' = " + std::to_string(s.ny) + " (allowed: an even number, so a row of nodes lies at mid-height for the crack)");
    const int i_left = static_cast<int>(std::lround((0.5 * s.width_m - s.crack_half_length_m) / hx));
    const int i_right = s.nx - i_left;
    if (i_right <= i_left) throw InputError(s.file + ": key 'crack.half_length_m' is below one element; refine the mesh");
    r.half_length_m = 0.5 * (i_right - i_left) * hx;
    if (std::abs(r.half_length_m - s.crack_half_length_m) > 0.01 * s.crack_half_length_m)
      std::cerr << "continuum: crack half-length snapped to the mesh: " << s.crack_half_length_m << " -> " << r.half_length_m << " m\n";
    seam = add_crack_seam(mesh, 0.5 * s.height_m, i_left * hx, i_right * hx, tol);
  }
  const PlaneElasticity mat = material(law, s.plane);
  const ElasticOperator elastic(mesh, mat);
  r.info = {mesh.num_nodes(), static_cast<int>(mesh.tri.size()), mat.description};

  // 2. Loading. Grip: base fixed, top displaced rigidly by delta (x held); sigma = reaction / W.
  //    Traction: sigma on top and base, u_x held at the mid-width node of both, u_y at the base one.
  std::vector<std::pair<int, double>> fixed;
  Vec f = Vec::Zero(mesh.num_dofs());
  std::vector<int> top, bottom;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (mesh.x[n].y() > s.height_m - tol) top.push_back(n);
    if (mesh.x[n].y() < tol) bottom.push_back(n);
  }
  const double delta = s.stress_Pa / mat.C(1, 1) * s.height_m;  // a trial grip displacement
  if (s.grip) {
    for (int n : bottom) fixed.emplace_back(2 * n, 0.0), fixed.emplace_back(2 * n + 1, 0.0);
    for (int n : top) fixed.emplace_back(2 * n, 0.0), fixed.emplace_back(2 * n + 1, delta);
  } else {
    if (s.nx % 2 != 0) throw InputError(s.file + ": key 'geometry.nx' must be even for load.kind = \"traction\" (a node at mid-width holds rigid motion)");
    add_edge_traction(mesh, top, {0.0, s.stress_Pa}, f);
    add_edge_traction(mesh, bottom, {0.0, -s.stress_Pa}, f);
    for (int n : bottom)
      if (std::abs(mesh.x[n].x() - 0.5 * s.width_m) < tol) fixed.emplace_back(2 * n, 0.0), fixed.emplace_back(2 * n + 1, 0.0);
    for (int n : top)
      if (std::abs(mesh.x[n].x() - 0.5 * s.width_m) < tol) fixed.emplace_back(2 * n, 0.0);
  }
  Vec u = solve_static(elastic, fixed, f);
  if (s.grip) {
    read_grip(r, mesh, elastic, u, top, s, delta, cracked);
  } else {
    r.applied_stress_Pa = s.stress_Pa;
  }
  if (!cracked) return r;

  read_crack_tip(r, mesh, elastic, u, seam, mat, s, law);
  return r;
}

}  // namespace granlab::continuum
