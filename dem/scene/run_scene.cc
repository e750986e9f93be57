#include "dem/scene/run_scene.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "core/errors.h"
#include "dem/scene/checkpoint.h"
#include "dem/crack_growth.h"
#include "dem/scene/frames.h"
#include "dem/scene/hdf5_io.h"
#include "dem/scene/run_options.h"
#include "dem/scene/scene_file.h"
#include "dem/simulation.h"

namespace granlab::dem {

std::string checkpoint_path(const SceneRunRequest& a) {
  return a.checkpoint.empty() ? std::filesystem::path(a.scene).stem().string() + ".checkpoint.h5" : a.checkpoint;
}

std::optional<RunSummary> run_scene(const SceneRunRequest& a, const BeforeFirstStep& before) {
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
  if (before && !before(sc, w, o, st)) return std::nullopt;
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
  RunSummary summary = run_summary(sc, w, st, o, r);
  check_finite(summary);
  return summary;
}

}  // namespace granlab::dem
