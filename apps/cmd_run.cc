// granlab run SCENE [--set key=value]... [--out FILE.h5] [--json] [--plan]
//                   [--checkpoint-every N [--checkpoint F.h5]] [--resume F.h5]
// Steps: parse, check every output file before any work, run the scene with its outputs
// (dem/scene/run_scene.h) describing the plan on stderr first, print the summary
// (results/run.h).
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "core/errors.h"
#include "core/output.h"
#include "core/result_check.h"
#include "dem/scene/frames.h"
#include "dem/scene/run_scene.h"
#include "dem/scene/size_estimate.h"
#include "dem/simulation.h"
#include "results/run.h"

namespace granlab::app {

namespace {

struct RunArgs {
  dem::SceneRunRequest request;
  bool json = false, plan_only = false;
};

// Every output before any work: not an input, a place that takes the file. The checkpoint may
// be the file resumed from (it is read whole before the first step, then rewritten).
void check_outputs(const dem::SceneRunRequest& a) {
  std::vector<std::string> inputs = {a.scene};
  if (!a.resume.empty()) inputs.push_back(a.resume);
  if (!a.out.empty()) {
    output::check_file("--out", a.out, inputs);
    output::check_file("--out (its ParaView frames)", dem::frames_path(a.out), inputs);
    output::check_file("--out (its XDMF index)", dem::xdmf_path(a.out), inputs);
  }
  if (a.checkpoint_every) output::check_file("--checkpoint", dem::checkpoint_path(a), {a.scene});
  if (!a.checkpoint.empty() && !a.checkpoint_every)
    throw InputError("--checkpoint '" + a.checkpoint + "': given without --checkpoint-every N");
}

// The plan, the stable step and the size estimates on stderr before the run starts.
void describe(const dem::Scene& sc, const dem::World& w, const dem::RunOptions& o, const dem::StableStep& st) {
  std::cerr << dem::plan_run(w, o).describe();
  std::cerr << "stable step " << st.dt_stable_s << " s (" << st.method << "), dt = " << o.dt_s << " s, " << o.steps
            << " steps\n";
  std::cerr << "estimate: setup " << dem::describe(dem::estimate_setup(sc)) << "; run "
            << dem::describe(dem::estimate_run(w, o)) << "\n";
  // Measured on the shipped breaking scenes (docs/convergence.md): above this fraction the
  // peak reaction and the released energy of a breaking run still move with the step.
  if (sc.crack_growth && sc.dt_fraction > dem::kConvergedBreakingFraction)
    std::cerr << "warning: crack growth at time.dt_fraction = " << sc.dt_fraction << ": breaking runs converge in "
              << "the step at " << dem::kConvergedBreakingFraction << " and below (peak reaction within 1 %, released "
              << "energy within 5 % on the shipped lattice; a disordered deposit's released energy needs 1/16, "
              << "docs/convergence.md); check yours with a smaller step\n";
}

// Progress lines on stderr for runs long enough to want them (and never under --json).
constexpr std::size_t kProgressFromSteps = 100000;

}  // namespace

void register_run(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  dem::SceneRunRequest& r = args->request;
  auto* cmd = app.add_subcommand("run", "Run any scene file");
  cmd->add_option("scene", r.scene, "scene file (TOML)")->required();
  cmd->add_option("--set", r.sets, "override a scene key: dotted.key=value");
  cmd->add_option("--out", r.out, "HDF5 output file (and its ParaView frames beside it: F.frames.h5, F.xmf)");
  cmd->add_flag("--json", args->json, "print one JSON object on stdout");
  cmd->add_flag("--plan", args->plan_only, "print the run plan and stop");
  cmd->add_option("--checkpoint-every", r.checkpoint_every,
                  "write a checkpoint every N steps (and on SIGINT/SIGTERM) to --checkpoint")
      ->check(CLI::Range(std::size_t(1), std::size_t(1) << 40));
  cmd->add_option("--checkpoint", r.checkpoint, "checkpoint file (default ./STEM.checkpoint.h5)");
  cmd->add_option("--resume", r.resume,
                  "continue from this checkpoint of the same scene (the run length may grow by --set time.steps)");
  cmd->callback([args] {
    check_outputs(args->request);
    const auto summary = dem::run_scene(
        args->request, [&](const dem::Scene& sc, const dem::World& w, dem::RunOptions& o, const dem::StableStep& st) {
          describe(sc, w, o, st);
          o.progress = !args->json && o.steps >= kProgressFromSteps;
          return !args->plan_only;
        });
    if (!summary) return;  // --plan
    const nlohmann::json j = results::to_json(*summary);
    result::check_finite(j, "run");
    (args->json ? std::cout : std::cerr) << j.dump(2) << "\n";
  });
}

}  // namespace granlab::app
