// granlab bench [--json] [--out DIR] [--quick] [--only kernel|setup|plan|tradeoffs|continuum|static]
// Speed and run time against error (bench/suite.h). Steps: parse, run the suite, print.
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "bench/suite.h"
#include "core/output.h"

namespace granlab::app {

void register_bench(CLI::App& app) {
  auto a = std::make_shared<bench::SuiteOptions>();
  auto json = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("bench", "Speed, and run time against error");
  cmd->add_flag("--json", *json, "print one JSON object on stdout");
  cmd->add_option("--out", a->out, "directory for the trade-off plots (PNG)");
  cmd->add_flag("--quick", a->quick, "small sizes and single repetitions (a smoke run)");
  cmd->add_option("--only", a->only, "one part: kernel, setup, plan, tradeoffs, continuum or static")
      ->check(CLI::IsMember({"kernel", "setup", "plan", "tradeoffs", "continuum", "static"}));
  cmd->callback([a, json] {
    if (!a->out.empty()) output::check_dir("--out", a->out);
    const nlohmann::json j = bench::run_suite(*a);
    if (*json) std::cout << j.dump(2) << "\n";
    else std::cerr << j.dump(2) << "\n";
  });
}

}  // namespace granlab::app
