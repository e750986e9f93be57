// granlab run SCENE [--set key=value]... [--out FILE.h5] [--json] [--plan]
//                   [--checkpoint-every N [--checkpoint F.h5]] [--resume F.h5]
// Steps: load the scene, prepare the run (world, stable step, options; from a checkpoint when
// resuming), plan, run, write.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "core/output.h"
#include "core/result_check.h"
#include "core/errors.h"
#include "dem/checkpoint.h"
#include "dem/crack_growth.h"
#include "dem/frames.h"
#include "dem/hdf5_io.h"
#include "dem/run_options.h"
#include "dem/run_summary.h"
#include "dem/scene_file.h"
#include "dem/simulation.h"
#include "dem/size_estimate.h"

namespace granlab::app {

namespace {

struct RunArgs {
  std::string scene;
  std::vector<std::string> sets;
  std::string out;
  bool json = false;
  bool plan_only = false;
  std::size_t checkpoint_every = 0;
  std::string checkpoint;  // default ./STEM.checkpoint.h5
  std::string resume;
};

std::string checkpoint_path(const RunArgs& a) {
  return a.checkpoint.empty() ? std::filesystem::path(a.scene).stem().string() + ".checkpoint.h5" : a.checkpoint;
}

void run_scene(const RunArgs& a) {
  std::vector<std::string> inputs = {a.scene};
  if (!a.resume.empty()) inputs.push_back(a.resume);
  if (!a.out.empty()) {
    output::check_file("--out", a.out, inputs);
    output::check_file("--out (its ParaView frames)", dem::frames_path(a.out), inputs);
    output::check_file("--out (its XDMF index)", dem::xdmf_path(a.out), inputs);
  }
  if (a.checkpoint_every) output::check_file("--checkpoint", checkpoint_path(a), {a.scene});
  if (!a.checkpoint.empty() && !a.checkpoint_every)
    throw InputError("--checkpoint '" + a.checkpoint + "': given without --checkpoint-every N");
  const dem::Scene sc = dem::load_scene(a.scene, a.sets);
  std::optional<dem::Checkpoint> ck;
  if (!a.resume.empty()) {
    ck = dem::read_checkpoint(a.resume);
    dem::check_resumable(*ck, a.resume, sc);
  }
  dem::PreparedRun prepared = dem::prepare_run(sc);
  dem::World& w = prepared.world;
  const dem::StableStep& st = prepared.stable;
  dem::RunOptions& o = prepared.options;
  const dem::World initial = w;
  dem::CrackLog breaks;  // kept for the HDF5 output when the scene grows cracks
  if (sc.crack_growth) o.evolution = dem::make_crack_growth(dem::CrackLaw{}, &breaks, false);
  if (ck) {
    if (ck->step >= o.steps)
      throw InputError(a.resume + ": the checkpoint is at step " + std::to_string(ck->step) + " and the scene runs " +
                       std::to_string(o.steps) + " steps; allowed: more steps (--set time.steps=N)");
    dem::apply_checkpoint(*ck, w, a.resume);
    breaks = ck->breaks;
    o.resume_loop = &ck->loop;
    o.resume_result = &ck->result;
    std::cerr << "resuming " << a.resume << " at step " << ck->step << "\n";
  }
  if (a.checkpoint_every) {
    const std::string path = checkpoint_path(a);
    o.checkpoint_every = a.checkpoint_every;
    o.checkpoint = [&sc, path, &breaks, crack = sc.crack_growth](const dem::World& world, const dem::LoopState& loop,
                                                                const dem::RunResult& r) {
      dem::write_checkpoint(path, sc, world, loop, r, crack ? &breaks : nullptr);
    };
  }
  o.progress = !a.json && o.steps >= 100000;
  const dem::RunPlan plan = dem::plan_run(w, o);
  std::cerr << plan.describe();
  std::cerr << "stable step " << st.dt_stable_s << " s (" << st.method << "), dt = " << o.dt_s << " s, "
            << o.steps << " steps\n";
  std::cerr << "estimate: setup " << dem::describe(dem::estimate_setup(sc)) << "; run "
            << dem::describe(dem::estimate_run(w, o)) << "\n";
  if (a.plan_only) return;
  std::unique_ptr<dem::FrameWriter> frames;
  if (!a.out.empty()) {
    frames = std::make_unique<dem::FrameWriter>(a.out, w);
    const std::size_t first = ck ? ck->step : 0;
    frames->write(w, first, double(first) * o.dt_s, sc.crack_growth ? &breaks : nullptr);
    if (sc.frame_every) {
      o.frame_every = sc.frame_every;
      o.frame = [&](const dem::World& world, std::size_t step) {
        frames->write(world, step, double(step) * o.dt_s, sc.crack_growth ? &breaks : nullptr);
      };
    }
  }
  const dem::RunResult r = dem::run(w, o, st);
  if (frames) {
    if (frames->last_step() != r.steps_done)
      frames->write(w, r.steps_done, double(r.steps_done) * o.dt_s, sc.crack_growth ? &breaks : nullptr);
    frames->commit();
  }
  if (!a.out.empty()) {
    dem::write_run_h5(a.out, initial, w, r, dem::scene_provenance(sc), sc.crack_growth ? &breaks : nullptr);
    std::cerr << "wrote " << a.out << "\n";
  }
  const nlohmann::json j = dem::run_summary(sc, w, st, o, r);
  result::check_finite(j, "run");
  if (a.json) std::cout << j.dump(2) << "\n";
  else std::cerr << j.dump(2) << "\n";
}

}  // namespace

void register_run(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run any scene file");
  cmd->add_option("scene", args->scene, "scene file (TOML)")->required();
  cmd->add_option("--set", args->sets, "override a scene key: dotted.key=value");
  cmd->add_option("--out", args->out, "HDF5 output file");
  cmd->add_flag("--json", args->json, "print one JSON object on stdout");
  cmd->add_flag("--plan", args->plan_only, "print the run plan and stop");
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "write a checkpoint every N steps (and on SIGINT/SIGTERM) to --checkpoint")
      ->check(CLI::Range(std::size_t(1), std::size_t(1) << 40));
  cmd->add_option("--checkpoint", args->checkpoint, "checkpoint file (default ./STEM.checkpoint.h5)");
  cmd->add_option("--resume", args->resume,
                  "continue from this checkpoint of the same scene (the run length may grow by --set time.steps)");
  cmd->callback([args] { run_scene(*args); });
}

}  // namespace granlab::app
