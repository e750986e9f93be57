// A run prepared from a scene: the world, its stable step and the run options, so that no
// caller chooses the step itself. The step is a fraction of the stable step
// (dem/stable_step.h, docs/physics.md section 5),
//     dt = dt_fraction * dt_stable,
// and a run given by its duration takes ceil(duration / dt) steps.
#pragma once
#include <cstddef>

#include "dem/scene/scene_file.h"
#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "dem/world.h"

namespace granlab::dem {

struct PreparedRun {
  World world;
  StableStep stable;
  RunOptions options;
};

// The stable step of a world as it will run: its bonds, and its contacts when they are on.
StableStep world_stable_step(const World& w);

// The run's step, length and probes. The step is scene.dt_fraction of the stable step.
RunOptions build_run_options(const Scene& scene, const World& w, const StableStep& stable);

// Builds the scene's world, finds its stable step and sets the run options from the scene.
PreparedRun prepare_run(const Scene& scene);
// The same for a world already built (a turned or otherwise altered sample of the scene).
PreparedRun prepare_run(World world, const Scene& scene);
// A world made without a scene, at dt_fraction of its stable step for duration_s; the
// probes, the sampling and the bond evolution are left to the caller.
PreparedRun prepare_run(World world, double dt_fraction, double duration_s);

}  // namespace granlab::dem
