// `granlab run` as a library call: a scene run with its outputs (docs/cli.md, "granlab run"):
// the HDF5 result, the ParaView frames beside it (dem/scene/frames.h), checkpoints and a
// resume (dem/scene/checkpoint.h). The caller checks the output files before (apps/cmd_run.cc
// names them by its options) and may look at the prepared run before its first step.
#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dem/scene/run_summary.h"
#include "dem/scene/scene_file.h"
#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "dem/world.h"

namespace granlab::dem {

struct SceneRunRequest {
  std::string scene;
  std::vector<std::string> sets;
  std::string out;                   // F.h5, with F.frames.h5 and F.xmf beside it; "": none
  std::size_t checkpoint_every = 0;  // 0: no checkpoints
  std::string checkpoint;            // "": ./STEM.checkpoint.h5 (checkpoint_path)
  std::string resume;                // a checkpoint to continue from; "": none
};

std::string checkpoint_path(const SceneRunRequest& request);

// Called once the run is prepared (resumed, if asked), before its first step: to describe it
// or to set its options' progress; false stops there (nothing is run or written).
using BeforeFirstStep = std::function<bool(const Scene&, const World&, RunOptions&, const StableStep&)>;

// The run's summary, checked for non-finite numbers; nullopt when `before` stopped it.
std::optional<RunSummary> run_scene(const SceneRunRequest& request, const BeforeFirstStep& before = {});

}  // namespace granlab::dem
