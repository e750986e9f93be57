// granlab table1 [--scene FILE] [--out DIR] [--json]
// The six cases of the paper's Table 1 on the paper's sample, side by side with the paper.
// Each case is the baseline scene with the overrides listed in data/paper/table1.json.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "apps/commands.h"
#include "core/output.h"
#include "core/result_check.h"
#include "lab/table1.h"

namespace granlab::app {

namespace {

struct Table1Args {
  std::string scene = lab::paper_table1_scene();
  std::string out;
  bool json = false;
};

void print_table(const nlohmann::json& t) {
  std::fprintf(stderr, "%-4s %-32s %7s %7s %6s %9s | %9s %9s %6s %9s | %6s %6s | %7s %7s\n", "test", "", "c_l", "c_s",
               "nu", "E/rho", "paper c_l", "paper c_s", "nu", "E/rho", "bonds", "paper", "phys cl", "phys cs");
  for (const auto& c : t["cases"]) {
    const auto& pc = c["estimators"]["paper_convention"];
    const auto& p = c["paper"];
    std::fprintf(stderr, "%-4d %-32s %7.0f %7.0f %6.3f %9.3g | %9.0f %9.0f %6.3f %9.3g | %6d %6d | %7.0f %7.0f\n",
                 c["test"].get<int>(), c["description"].get<std::string>().c_str(), pc["c_l_m_s"].get<double>(),
                 pc["c_s_m_s"].get<double>(), pc["nu"].get<double>(), pc["E_over_rho_m2_s2"].get<double>(),
                 p["c_l_m_s"].get<double>(), p["c_s_m_s"].get<double>(), p["nu"].get<double>(),
                 p["E_over_rho_m2_s2"].get<double>(), c["n_bonds"].get<int>(), p["n_bonds"].get<int>(),
                 c["c_l_m_s"].get<double>(), c["c_s_m_s"].get<double>());
  }
  std::fprintf(stderr,
               "left block: the paper's convention (cycle counting, c = 2 L cycles / time), compared like with like;\n"
               "'phys': physical travel speeds (arrival regression), which the macroscopic constants use.\n");
}

}  // namespace

void register_table1(CLI::App& app) {
  auto a = std::make_shared<Table1Args>();
  auto* cmd = app.add_subcommand("table1", "The six cases of the paper's Table 1, side by side with the paper");
  cmd->add_option("--scene", a->scene, "baseline scene (default: data/scenes/paper_wave.toml)");
  cmd->add_option("--out", a->out, "directory for the figures (Figs. 2-4 of test 1)");
  cmd->add_flag("--json", a->json, "print one JSON object on stdout");
  cmd->callback([a] {
    if (!a->out.empty()) output::check_dir("--out", a->out, {a->scene});
    const auto t0 = std::chrono::steady_clock::now();
    nlohmann::json t = lab::run_table1(a->scene, a->out, true);
    t["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result::check_finite(t, "table1");
    if (a->json) std::cout << t.dump(2) << "\n";
    else print_table(t);
    std::cerr << "table1: " << t["wall_s"].get<double>() << " s\n";
  });
}

}  // namespace granlab::app
