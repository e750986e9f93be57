// granlab demo [--out DIR]: the whole pipeline on the shipped data (compare/demo.h).
// Steps: parse, run, print the report.
#include <iostream>
#include <memory>

#include "apps/commands.h"
#include "compare/demo.h"
#include "core/output.h"

namespace granlab::app {

void register_demo(CLI::App& app) {
  auto opt = std::make_shared<compare::DemoOptions>();
  auto* cmd = app.add_subcommand("demo", "The whole pipeline on the shipped data: the main job");
  cmd->add_option("--out", opt->out, "output directory (default out/demo)");
  cmd->callback([opt] {
    output::check_dir("--out", opt->out);
    std::cout << compare::run_demo(*opt);
  });
}

}  // namespace granlab::app
