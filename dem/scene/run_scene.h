// `granlab run` as a library call: a scene run with its outputs (docs/cli.md, "granlab run"):
// the HDF5 result, the ParaView frames beside it (dem/scene/frames.h), checkpoints and a resume
// (dem/scene/checkpoint.h). Every output is checked before the scene is even read, and the plan,
// the stable step and the size estimates go to stderr before the run starts.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace granlab::dem {

struct SceneRunRequest {
  std::string scene;
  std::vector<std::string> sets;
  std::string out;                   // F.h5, with F.frames.h5 and F.xmf beside it; "": none
  bool plan_only = false;            // print the plan and estimates, and stop
  bool progress = true;              // progress lines on stderr for long runs
  bool describe = true;              // the plan, stable step and estimates on stderr
  std::size_t checkpoint_every = 0;  // 0: no checkpoints
  std::string checkpoint;            // "": ./STEM.checkpoint.h5
  std::string resume;                // a checkpoint to continue from; "": none
};

// The run's summary (dem/scene/run_summary.h), checked for non-finite numbers; empty after a plan.
nlohmann::json run_scene(const SceneRunRequest& request);

}  // namespace granlab::dem
