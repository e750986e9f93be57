#include "dem/run_options.h"

#include <cmath>
#include <string>

#include "core/errors.h"
#include "dem/build_world.h"
#include "dem/crack_growth.h"
#include "dem/probes.h"

namespace granlab::dem {

namespace {

// dt = fraction * dt_stable; `steps` steps, or ceil(duration / dt) when steps is 0.
void set_step(RunOptions& o, const StableStep& stable, double fraction, std::size_t steps, double duration_s,
              const std::string& what) {
  o.dt_s = fraction * stable.dt_stable_s;
  if (!std::isfinite(o.dt_s) || o.dt_s <= 0)
    throw InputError(what + " has no stiffness to set a time step (no bonds and no contacts)");
  o.steps = steps ? steps : std::size_t(std::ceil(duration_s / o.dt_s));
}

}  // namespace

StableStep world_stable_step(const World& w) {
  return stable_step(w.p, w.bonds, w.contacts ? &w.contact : nullptr);
}

RunOptions build_run_options(const Scene& sc, const World& w, const StableStep& stable) {
  RunOptions o;
  set_step(o, stable, sc.dt_fraction, sc.steps, sc.duration_s, sc.path + ": the scene");
  o.sample_every = sc.sample_every;
  o.region_probe = horizontal_regions(w, sc.regions, sc.region_component == "x" ? 0 : 1);
  o.reaction_group = sc.reaction_group.empty() ? -1 : w.group_index(sc.reaction_group);
  if (sc.crack_growth) o.evolution = make_crack_growth(CrackLaw{}, nullptr, false);
  return o;
}

PreparedRun prepare_run(World world, const Scene& scene) {
  PreparedRun r;
  r.world = std::move(world);
  r.stable = world_stable_step(r.world);
  r.options = build_run_options(scene, r.world, r.stable);
  return r;
}

PreparedRun prepare_run(const Scene& scene) { return prepare_run(build_world(scene), scene); }

PreparedRun prepare_run(World world, double dt_fraction, double duration_s) {
  PreparedRun r;
  r.world = std::move(world);
  r.stable = world_stable_step(r.world);
  set_step(r.options, r.stable, dt_fraction, 0, duration_s, "the sample");
  return r;
}

}  // namespace granlab::dem
