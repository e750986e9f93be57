// granlab run SCENE [--set key=value]... [--out FILE.h5] [--json] [--plan]
//                   [--checkpoint-every N [--checkpoint F.h5]] [--resume F.h5]
// Steps: parse, run the scene with its outputs (dem/scene/run_scene.h), print the summary.
#include <iostream>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "dem/scene/run_scene.h"

namespace granlab::app {

void register_run(CLI::App& app) {
  auto args = std::make_shared<dem::SceneRunRequest>();
  auto json = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("run", "Run any scene file");
  cmd->add_option("scene", args->scene, "scene file (TOML)")->required();
  cmd->add_option("--set", args->sets, "override a scene key: dotted.key=value");
  cmd->add_option("--out", args->out, "HDF5 output file (and its ParaView frames beside it: F.frames.h5, F.xmf)");
  cmd->add_flag("--json", *json, "print one JSON object on stdout");
  cmd->add_flag("--plan", args->plan_only, "print the run plan and stop");
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "write a checkpoint every N steps (and on SIGINT/SIGTERM) to --checkpoint")
      ->check(CLI::Range(std::size_t(1), std::size_t(1) << 40));
  cmd->add_option("--checkpoint", args->checkpoint, "checkpoint file (default ./STEM.checkpoint.h5)");
  cmd->add_option("--resume", args->resume,
                  "continue from this checkpoint of the same scene (the run length may grow by --set time.steps)");
  cmd->callback([args, json] {
    args->progress = !*json;
    const nlohmann::json j = dem::run_scene(*args);
    if (j.is_null()) return;  // --plan
    if (*json) std::cout << j.dump(2) << "\n";
    else std::cerr << j.dump(2) << "\n";
  });
}

}  // namespace granlab::app
