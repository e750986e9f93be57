#include "inverse/network_start.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include "core/elastic.h"
#include "inverse/inverse.h"
#include "inverse/laboratories.h"
#include "inverse/wall_clock.h"
#include "network/report.h"

namespace granlab::inverse {

namespace {

struct Speeds {
  double cl = 0, cs = 0;
};

// The exact estimate's long-wave speeds along the deposition, averaged over the training
// packings, seeded as the objective seeds them (wave_lab_model: seed 1 keeps the scene's own).
Speeds model_speeds(const Study& s, const std::vector<double>& x) {
  const SeedBlock b = training_seeds(s);
  Speeds m;
  for (int seed = b.first; seed < b.first + b.count; ++seed) {
    std::vector<std::string> sets = overrides_for(s, x);
    if (seed != 1) sets.push_back("sample.deposit.seed=" + std::to_string(seed));
    const network::NetworkReport r = network::network_report(s.scene, sets, "bulk", false);
    m.cl += std::sqrt(r.estimates.exact(1, 1) / r.rho_bulk_kg_m3) / b.count;
    m.cs += std::sqrt(r.estimates.exact(2, 2) / r.rho_bulk_kg_m3) / b.count;
  }
  return m;
}

// The target speeds and the laboratory's readings at the given start, in the targets' convention.
void targets_and_readings(const Study& s, const Outputs& y, NetworkStart& n) {
  const Target* tl = find_target(s, Quantity::kCl);
  const Target* ts = find_target(s, Quantity::kCs);
  bool paper = false;
  if (tl && ts && tl->paper_convention == ts->paper_convention) {
    n.target_cl = tl->value;
    n.target_cs = ts->value;
    paper = tl->paper_convention;
  } else {
    const Target* tE = find_target(s, Quantity::kE);
    const Target* tnu = find_target(s, Quantity::kNu);
    paper = tE->paper_convention;
    const double E_over_rho = tE->value / y[kRhoBulk];
    n.target_cl = elastic::longitudinal_speed(E_over_rho, tnu->value);
    n.target_cs = elastic::shear_speed(E_over_rho, tnu->value);
  }
  n.dem_cl = paper ? y[kClPaper] : y[kClPhysical];
  n.dem_cs = paper ? y[kCsPaper] : y[kCsPhysical];
}

// log of the corrected model's c_s / c_l over the targets'.
struct RatioMismatch {
  const Study& s;
  std::vector<double> x;
  std::size_t j;  // the other free parameter
  double rl, rs, target;
  int* runs;
  double operator()(double u) {
    x[j] = s.parameters[j].to_value(u);
    const Speeds m = model_speeds(s, x);
    ++*runs;
    return std::log(rs * m.cs / (rl * m.cl)) - target;
  }
};

// The other parameter's unit-box value: a root of g bracketed on a grid and bisected, or the
// grid point with the smallest |g|. `resolution`: when g moves by less than this over the
// whole box, the model cannot tell the parameter from the speeds (the deposit's bond width:
// c_s / c_l moves by under 1 % from alpha = 0.25 to 1), and it stays at u0.
double place_other(RatioMismatch& g, double u0, double resolution, std::string& note) {
  constexpr int kGrid = 8;
  std::vector<double> u(kGrid + 1), v(kGrid + 1);
  for (int k = 0; k <= kGrid; ++k) u[k] = double(k) / kGrid, v[k] = g(u[k]);
  const double range = *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
  if (!(range > resolution)) {
    note = "c_s / c_l of the model moves by " + std::to_string(range) + " (log) over the bounds of " +
           g.s.parameters[g.j].key + ", under the targets' tolerances (" + std::to_string(resolution) +
           "): kept at the given start, bond.E_Pa placed alone";
    return u0;
  }
  int best = -1;
  for (int k = 0; k < kGrid; ++k)
    if ((v[k] <= 0) != (v[k + 1] <= 0) &&
        (best < 0 || std::abs(0.5 * (u[k] + u[k + 1]) - u0) < std::abs(0.5 * (u[best] + u[best + 1]) - u0)))
      best = k;
  if (best < 0) {
    const auto k = std::min_element(v.begin(), v.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
    note = "no root of the speed ratio in the bounds; the grid point nearest to it";
    return u[std::size_t(k - v.begin())];
  }
  double lo = u[best], hi = u[best + 1], glo = v[best];
  for (int it = 0; it < 12; ++it) {
    const double mid = 0.5 * (lo + hi), gm = g(mid);
    if ((gm <= 0) == (glo <= 0)) lo = mid, glo = gm;
    else hi = mid;
  }
  note = "speed ratio matched by bisection (bracket nearest the given start)";
  return 0.5 * (lo + hi);
}

// The sum of the speed (or E and nu) targets' relative tolerances, 1 % for one without.
double speed_resolution(const Study& s) {
  const bool speeds = find_target(s, Quantity::kCl) && find_target(s, Quantity::kCs);
  double sum = 0;
  for (Quantity q : speeds ? std::vector<Quantity>{Quantity::kCl, Quantity::kCs}
                           : std::vector<Quantity>{Quantity::kE, Quantity::kNu}) {
    const double t = find_target(s, q)->tolerance;
    sum += t >= 0 ? t : 0.01;
  }
  return sum;
}

}  // namespace

NetworkStart place_network_start(Objective& objective) {
  const auto t0 = std::chrono::steady_clock::now();
  const Study& s = objective.study();
  NetworkStart n;
  for (const auto& p : s.parameters) n.given.push_back(p.start);
  n.x = n.given;
  objective(n.given);
  const Evaluation& e = objective.last_asked();
  if (e.failed) {
    n.note = "the laboratory failed at the given start (" + e.failure + "); the given start is kept";
    return n;
  }
  targets_and_readings(s, e.y, n);
  const Speeds m0 = model_speeds(s, n.given);
  n.model_evaluations = 1;
  n.model_cl = m0.cl;
  n.model_cs = m0.cs;
  const double rl = n.dem_cl / m0.cl, rs = n.dem_cs / m0.cs;
  std::size_t iE = 0;
  for (std::size_t i = 0; i < s.parameters.size(); ++i)
    if (s.parameters[i].key == "bond.E_Pa") iE = i;
  Speeds m = m0;
  n.note = "bond.E_Pa alone";
  for (std::size_t j = 0; j < s.parameters.size(); ++j) {
    if (j == iE) continue;
    RatioMismatch g{s, n.given, j, rl, rs, std::log(n.target_cs / n.target_cl), &n.model_evaluations};
    n.x[j] = s.parameters[j].to_value(place_other(g, s.parameters[j].to_unit(s.parameters[j].start), speed_resolution(s), n.note));
    m = model_speeds(s, n.x);
    ++n.model_evaluations;
  }
  const double Al = rl * m.cl / n.target_cl, As = rs * m.cs / n.target_cs;
  const FreeParameter& pE = s.parameters[iE];
  n.x[iE] = std::clamp(n.given[iE] / (Al * As), pE.min, pE.max);
  const double scale = std::sqrt(n.x[iE] / n.given[iE]);
  n.predicted_cl = scale * rl * m.cl;
  n.predicted_cs = scale * rs * m.cs;
  n.wall_s = seconds_since(t0);
  std::cerr << "inverse: network-model start";
  for (std::size_t i = 0; i < s.parameters.size(); ++i) std::cerr << " " << s.parameters[i].key << "=" << n.x[i];
  std::cerr << " (corrected model c_l " << n.predicted_cl << ", c_s " << n.predicted_cs << " m/s; " << n.model_evaluations
            << " model runs, " << n.wall_s << " s)\n";
  return n;
}

nlohmann::json network_start_json(const Study& s, const NetworkStart& n) {
  nlohmann::json given = nlohmann::json::object(), placed = nlohmann::json::object();
  for (std::size_t i = 0; i < s.parameters.size(); ++i) {
    given[s.parameters[i].key] = n.given[i];
    placed[s.parameters[i].key] = n.x[i];
  }
  return {{"given", given}, {"placed", placed}, {"target_c_l_m_s", n.target_cl}, {"target_c_s_m_s", n.target_cs},
          {"dem_c_l_m_s", n.dem_cl}, {"dem_c_s_m_s", n.dem_cs}, {"model_c_l_m_s", n.model_cl},
          {"model_c_s_m_s", n.model_cs}, {"predicted_c_l_m_s", n.predicted_cl},
          {"predicted_c_s_m_s", n.predicted_cs}, {"model_evaluations", n.model_evaluations},
          {"wall_s", n.wall_s}, {"note", n.note}};
}

}  // namespace granlab::inverse
