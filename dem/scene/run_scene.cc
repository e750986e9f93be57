#include "dem/scene/run_scene.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "core/errors.h"
#include "core/output.h"
#include "core/result_check.h"
#include "dem/scene/checkpoint.h"
#include "dem/crack_growth.h"
#include "dem/scene/frames.h"
#include "dem/scene/hdf5_io.h"
#include "dem/scene/run_options.h"
#include "dem/scene/run_summary.h"
#include "dem/scene/scene_file.h"
#include "dem/simulation.h"
#include "dem/scene/size_estimate.h"

namespace granlab::dem {

namespace {

std::string checkpoint_path(const SceneRunRequest& a) {
  return a.checkpoint.empty() ? std::filesystem::path(a.scene).stem().string() + ".checkpoint.h5" : a.checkpoint;
}

// Every output before any work: not an input, a place that takes the file. The checkpoint may
// be the file resumed from (it is read whole before the first step, then rewritten).
void check_outputs(const SceneRunRequest& a) {
  std::vector<std::string> inputs = {a.scene};
  if (!a.resume.empty()) inputs.push_back(a.resume);
  if (!a.out.empty()) {
    output::check_file("--out", a.out, inputs);
    output::check_file("--out (its ParaView frames)", frames_path(a.out), inputs);
    output::check_file("--out (its XDMF index)", xdmf_path(a.out), inputs);
  }
  if (a.checkpoint_every) output::check_file("--checkpoint", checkpoint_path(a), {a.scene});
  if (!a.checkpoint.empty() && !a.checkpoint_every)
    throw InputError("--checkpoint '" + a.checkpoint + "': given without --checkpoint-every N");
}

}  // namespace

nlohmann::json run_scene(const SceneRunRequest& a) {
  check_outputs(a);
  const Scene sc = load_scene(a.scene, a.sets);
  std::optional<Checkpoint> ck;
  if (!a.resume.empty()) {
    ck = read_checkpoint(a.resume);
    check_resumable(*ck, a.resume, sc);
  }
  PreparedRun prepared = prepare_run(sc);
  World& w = prepared.world;
  const StableStep& st = prepared.stable;
  RunOptions& o = prepared.options;
  const World initial = w;
  CrackLog breaks;  // kept for the HDF5 output when the scene grows cracks
  if (sc.crack_growth) o.evolution = make_crack_growth(CrackLaw{}, &breaks, false);
  if (ck) {
    if (ck->step >= o.steps)
      throw InputError(a.resume + ": the checkpoint is at step " + std::to_string(ck->step) + " and the scene runs " +
                       std::to_string(o.steps) + " steps; allowed: more steps (--set time.steps=N)");
    apply_checkpoint(*ck, w, a.resume);
    breaks = ck->breaks;
    o.resume_loop = &ck->loop;
    o.resume_result = &ck->result;
    std::cerr << "resuming " << a.resume << " at step " << ck->step << "\n";
  }
  if (a.checkpoint_every) {
    const std::string path = checkpoint_path(a);
    o.checkpoint_every = a.checkpoint_every;
    o.checkpoint = [&sc, path, &breaks, crack = sc.crack_growth](const World& world, const LoopState& loop,
                                                                const RunResult& r) {
      write_checkpoint(path, sc, world, loop, r, crack ? &breaks : nullptr);
    };
  }
  o.progress = a.progress && o.steps >= 100000;
  if (a.describe || a.plan_only) {
    const RunPlan plan = plan_run(w, o);
    std::cerr << plan.describe();
    std::cerr << "stable step " << st.dt_stable_s << " s (" << st.method << "), dt = " << o.dt_s << " s, "
              << o.steps << " steps\n";
    std::cerr << "estimate: setup " << describe(estimate_setup(sc)) << "; run "
              << describe(estimate_run(w, o)) << "\n";
    // Measured on the shipped breaking scenes (docs/convergence.md): above this fraction the
    // peak reaction and the released energy of a breaking run still move with the step.
    if (sc.crack_growth && sc.dt_fraction > kConvergedBreakingFraction)
      std::cerr << "warning: crack growth at time.dt_fraction = " << sc.dt_fraction << ": breaking runs converge in "
                << "the step at " << kConvergedBreakingFraction << " and below (peak reaction within 1 %, released "
                << "energy within 5 % on the shipped lattice; a disordered deposit's released energy needs 1/16, "
                << "docs/convergence.md); check yours with a smaller step\n";
  }
  if (a.plan_only) return nullptr;
  std::unique_ptr<FrameWriter> frames;
  if (!a.out.empty()) {
    frames = std::make_unique<FrameWriter>(a.out, w);
    const std::size_t first = ck ? ck->step : 0;
    frames->write(w, first, double(first) * o.dt_s, sc.crack_growth ? &breaks : nullptr);
    if (sc.frame_every) {
      o.frame_every = sc.frame_every;
      o.frame = [&](const World& world, std::size_t step) {
        frames->write(world, step, double(step) * o.dt_s, sc.crack_growth ? &breaks : nullptr);
      };
    }
  }
  const RunResult r = run(w, o, st);
  if (frames) {
    if (frames->last_step() != r.steps_done)
      frames->write(w, r.steps_done, double(r.steps_done) * o.dt_s, sc.crack_growth ? &breaks : nullptr);
    frames->commit();
  }
  if (!a.out.empty()) {
    write_run_h5(a.out, initial, w, r, scene_provenance(sc), sc.crack_growth ? &breaks : nullptr);
    std::cerr << "wrote " << a.out << "\n";
  }
  nlohmann::json j = run_summary(sc, w, st, o, r);
  result::check_finite(j, "run");
  return j;
}

}  // namespace granlab::dem
