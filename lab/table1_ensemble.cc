#include "lab/table1_ensemble.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <utility>

#include "core/errors.h"
#include "core/parallel.h"
#include "dem/scene/scene.h"
#include "dem/labs/wave_lab.h"
#include "lab/table1.h"

namespace granlab::lab {

MeanSe mean_se(const std::vector<double>& v) {
  std::vector<double> x;
  for (double e : v)
    if (std::isfinite(e)) x.push_back(e);
  MeanSe m;
  m.n = int(x.size());
  if (x.empty()) return {std::nan(""), std::nan(""), 0};
  for (double e : x) m.mean += e / double(x.size());
  if (x.size() < 2) return m;
  double var = 0;
  for (double e : x) var += (e - m.mean) * (e - m.mean) / double(x.size() - 1);
  m.se = std::sqrt(var / double(x.size()));
  return m;
}

namespace {

struct Job {
  std::size_t case_index;
  int seed;
  dem::Scene scene;
};

// The scene of one test on one seed.
dem::Scene case_scene(const Table1Recipe& r, const Table1Case& c, int seed) {
  std::vector<std::string> sets = r.sets;
  sets.insert(sets.end(), c.changes.begin(), c.changes.end());
  sets.push_back("sample.deposit.seed=" + std::to_string(seed));
  return load_case_scene(r.scene, sets, c.test, c.changes);
}

// The listed tests' cases (no readings yet) and their scenes, one per test and seed.
std::vector<Table1Case> prepare_cases(const Table1Recipe& r, const std::vector<int>& tests, std::vector<Job>& jobs) {
  if (r.packings < 1) throw InputError("table1: --packings " + std::to_string(r.packings) + ": allowed: 1 or more");
  const nlohmann::json paper = load_paper_table1();
  for (int t : tests)
    if (t < 1 || t > int(paper["cases"].size()))
      throw InputError("table1: test " + std::to_string(t) + ": allowed: 1 to " + std::to_string(paper["cases"].size()));
  const std::map<std::string, std::pair<double, double>> rescale = {
      {"bond.E_Pa", {dem::load_scene(r.scene).bond.E_Pa, dem::load_scene(r.scene, r.sets).bond.E_Pa}}};
  std::vector<Table1Case> cases;
  for (const auto& pc : paper["cases"]) {
    const int test = pc["test"];
    bool wanted = tests.empty();
    for (int t : tests) wanted = wanted || t == test;
    if (!wanted) continue;
    Table1Case c;
    c.test = test;
    c.description = pc["description"];
    c.changes = scaled_changes(pc, rescale);
    c.paper_c_l_m_s = pc["c_l_m_s"];
    c.paper_c_s_m_s = pc["c_s_m_s"];
    c.paper_n_bonds = pc["n_bonds"];
    cases.push_back(c);
  }
  for (std::size_t k = 0; k < cases.size(); ++k)
    for (int p = 0; p < r.packings; ++p) jobs.push_back({k, r.first_seed + p, case_scene(r, cases[k], r.first_seed + p)});
  return cases;
}

}  // namespace

void check_table1_recipe(const Table1Recipe& r) {
  std::vector<Job> jobs;
  prepare_cases(r, {}, jobs);
}

std::vector<Table1Case> run_table1_cases(const Table1Recipe& r, const std::vector<int>& tests, bool progress) {
  std::vector<Job> jobs;
  std::vector<Table1Case> cases = prepare_cases(r, tests, jobs);
  std::size_t finished = 0;
  const std::vector<dem::WaveLabResult> runs = parallel::map<dem::WaveLabResult>(
      jobs.size(), [&](std::size_t i) { return dem::run_wave_lab(jobs[i].scene); },
      [&](std::size_t, const dem::WaveLabResult&) {
        ++finished;
        if (progress && (finished % 20 == 0 || finished == jobs.size()))
          std::cerr << "table1: " << finished << " of " << jobs.size() << " wave laboratories\n";
      });
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    Table1Case& c = cases[jobs[i].case_index];
    c.c_l_m_s.push_back(runs[i].paper.c_l_m_s);
    c.c_s_m_s.push_back(runs[i].paper.c_s_m_s);
    c.n_bonds.push_back(double(runs[i].n_bonds));
    c.seeds.push_back(jobs[i].seed);
    c.ratio_arrival.push_back(runs[i].physical.c_s_m_s / runs[i].physical.c_l_m_s);
    c.ratio_spectrum.push_back(runs[i].spectral.c_s_m_s / runs[i].spectral.c_l_m_s);
  }
  return cases;
}

namespace {

// A packing without a reading is null on purpose (core/result_check.h).
nlohmann::json nullable(const std::vector<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
  return out;
}

nlohmann::json reading(const std::vector<double>& v, double paper, double tolerance) {
  const MeanSe m = mean_se(v);
  const double rel = m.mean / paper - 1;
  return {{"mean", m.mean}, {"se", m.se}, {"packings_read", m.n}, {"paper", paper}, {"relative", rel},
          {"within_tolerance", std::fabs(rel) <= tolerance}};
}

}  // namespace

nlohmann::json table1_cases_json(const std::vector<Table1Case>& cases, double tolerance, bool per_packing) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : cases) {
    std::vector<double> ratio;
    for (std::size_t k = 0; k < c.c_l_m_s.size(); ++k) ratio.push_back(c.c_s_m_s[k] / c.c_l_m_s[k]);
    nlohmann::json j = {{"test", c.test},
                        {"description", c.description},
                        {"changes", c.changes},
                        {"packings", c.c_l_m_s.size()},
                        {"c_l_m_s", reading(c.c_l_m_s, c.paper_c_l_m_s, tolerance)},
                        {"c_s_m_s", reading(c.c_s_m_s, c.paper_c_s_m_s, tolerance)},
                        {"c_s_over_c_l", reading(ratio, c.paper_c_s_m_s / c.paper_c_l_m_s, tolerance)},
                        {"n_bonds", reading(c.n_bonds, c.paper_n_bonds, tolerance)},
                        {"c_s_over_c_l_arrival", reading(c.ratio_arrival, c.paper_c_s_m_s / c.paper_c_l_m_s, tolerance)},
                        {"c_s_over_c_l_spectrum", reading(c.ratio_spectrum, c.paper_c_s_m_s / c.paper_c_l_m_s, tolerance)}};
    if (per_packing)
      j["per_packing"] = {{"seeds", c.seeds}, {"c_l_m_s", nullable(c.c_l_m_s)}, {"c_s_m_s", nullable(c.c_s_m_s)},
                          {"n_bonds", c.n_bonds}};
    out.push_back(j);
  }
  return out;
}

}  // namespace granlab::lab
