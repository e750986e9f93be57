#include "lab/table1.h"
#include "core/data_dir.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <vector>

#include "core/errors.h"
#include "core/parallel.h"
#include "dem/scene/scene.h"
#include "dem/labs/wave_lab.h"
#include "lab/wave_report.h"

namespace granlab::lab {

nlohmann::json load_paper_table1() {
  const std::string path = data_path("paper/table1.json");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the paper's reference values");
  return nlohmann::json::parse(in);
}

std::vector<std::string> scaled_changes(const nlohmann::json& paper_case,
                                        const std::map<std::string, std::pair<double, double>>& rescale) {
  std::vector<std::string> out;
  for (const auto& set : paper_case["set"]) {
    std::string e = set.get<std::string>();
    const std::string key = e.substr(0, e.find('='));
    if (const auto it = rescale.find(key); it != rescale.end()) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s=%.17g", key.c_str(),
                    std::stod(e.substr(key.size() + 1)) / it->second.first * it->second.second);
      e = buf;
    }
    out.push_back(e);
  }
  return out;
}

dem::Scene load_case_scene(const std::string& scene, const std::vector<std::string>& sets, int test,
                           const std::vector<std::string>& changes) {
  try {
    return dem::load_scene(scene, sets);
  } catch (const InputError& e) {
    std::string list;
    for (const auto& s : changes) list += (list.empty() ? "" : ", ") + s;
    throw InputError(std::string(e.what()) + " (in Table 1's test " + std::to_string(test) +
                     (list.empty() ? std::string(")") : ", which sets " + list + ")"));
  }
}

std::string paper_table1_scene() { return data_path("scenes/paper_wave.toml"); }

nlohmann::json run_table1(const std::string& scene, const std::string& out_dir, bool progress) {
  const nlohmann::json paper = load_paper_table1();
  // Every case's scene (the file with that case's overrides) is read before the first runs, so
  // a scene that one case's overrides make invalid stops the command before any output.
  std::vector<dem::Scene> scenes;
  for (const auto& pc : paper["cases"]) {
    const std::vector<std::string> sets = pc["set"].get<std::vector<std::string>>();
    scenes.push_back(load_case_scene(scene, sets, pc["test"], sets));
  }
  if (progress)
    for (const auto& pc : paper["cases"])
      std::cerr << "table1: test " << pc["test"].get<int>() << " (" << pc["description"].get<std::string>() << ")\n";
  // The six cases side by side on the threads (each is small).
  const std::vector<dem::WaveLabResult> runs = parallel::map<dem::WaveLabResult>(
      scenes.size(), [&](std::size_t i) { return dem::run_wave_lab(scenes[i]); });
  nlohmann::json cases = nlohmann::json::array();
  std::size_t k = 0;
  for (const auto& pc : paper["cases"]) {
    const int test = pc["test"];
    const std::vector<std::string> sets = pc["set"].get<std::vector<std::string>>();
    const dem::Scene& sc = scenes[k];
    const dem::WaveLabResult& r = runs[k++];
    nlohmann::json c = wave_json(r);
    c["test"] = test;
    c["description"] = pc["description"];
    c["set"] = sets;
    c["paper"] = {{"c_l_m_s", pc["c_l_m_s"]}, {"c_s_m_s", pc["c_s_m_s"]}, {"nu", pc["nu"]},
                  {"E_over_rho_m2_s2", pc["E_over_rho_m2_s2"]}, {"n_bonds", pc["n_bonds"]},
                  {"porosity", paper["porosity"]}};
    c["E_over_E_b"] = r.E_Pa / sc.bond.E_Pa;
    if (!out_dir.empty() && test == 1) write_wave_figures(r, out_dir, "");
    cases.push_back(c);
  }
  return {{"cases", cases}, {"scene", scene}};
}

}  // namespace granlab::lab
