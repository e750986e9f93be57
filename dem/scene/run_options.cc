#include "dem/scene/run_options.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/errors.h"
#include "core/format.h"
#include "dem/scene/build_world.h"
#include "dem/crack_growth.h"
#include "dem/probes.h"
#include "dem/scene/size_estimate.h"

namespace granlab::dem {

namespace {

// dt = fraction * dt_stable; `steps` steps, or ceil(duration / dt) when steps is 0. The count
// is held to the step limit before it is converted (1e6 s at 1e-7 s is 1e13 steps).
void set_step(RunOptions& o, const StableStep& stable, double fraction, std::size_t steps, double duration_s,
              const SizeLimits& limits, const std::string& what, bool above_stable_allowed = false) {
  if (!(fraction > 0 && (fraction <= 1 || above_stable_allowed)))
    throw InputError(what + ": the step fraction " + short_number(fraction) +
                     " of the stable step is outside (0, 1], where velocity Verlet diverges");
  o.dt_s = fraction * stable.dt_stable_s;
  if (stable.omega_max == 0)
    throw InputError(what + " has no stiffness to set a time step (no bonds and no contacts)");
  if (!(std::isfinite(o.dt_s) && o.dt_s > 0)) {
    // Stiffness over mass out of the range of a double: the scene's density and bond modulus.
    throw InputError(what + ": the bonds' stiffness over the particles' mass is beyond the range of a double "
                     "(stable step " + short_number(stable.dt_stable_s) + " s); allowed: sample.density_kg_m3 and "
                     "bond.E_Pa whose ratio E/rho gives a finite, nonzero bond frequency");
  }
  const double n = steps ? double(steps) : std::ceil(duration_s / o.dt_s);
  check_steps(n, o.dt_s, limits, what);
  o.steps = std::size_t(n);
}

// An empty region would report a mean velocity of no particle at all: refused, not recorded as 0.
void require_filled_regions(const RegionProbe& probe, const Scene& sc) {
  const std::size_t n = probe.regions.size();
  for (std::size_t r = 0; r < n; ++r) {
    if (!probe.regions[r].empty()) continue;
    char where[64];
    std::snprintf(where, sizeof where, "%.4g mm", 1e3 * probe.region_height_m[r]);
    throw InputError(sc.path + ": key 'probes.regions': value " + std::to_string(n) + " leaves region " +
                     std::to_string(r + 1) + " (centred " + where +
                     " above the base) without a free particle; allowed: fewer regions, each at least one "
                     "particle row high");
  }
}

}  // namespace

StableStep world_stable_step(const World& w) {
  return stable_step(w.p, w.bonds, w.contacts ? &w.contact : nullptr);
}

RunOptions build_run_options(const Scene& sc, const World& w, const StableStep& stable) {
  RunOptions o;
  set_step(o, stable, sc.dt_fraction, sc.steps, sc.duration_s, sc.limits, sc.path + ": the scene",
           !sc.above_stable_reason.empty());
  o.sample_every = sc.sample_every;
  o.ledger_tolerance = sc.ledger_tolerance;
  o.region_probe = horizontal_regions(w, sc.regions, sc.region_component == Component::kX ? 0 : 1);
  require_filled_regions(o.region_probe, sc);
  check_run(estimate_run(w, o), sc.limits, sc.path + ": the scene");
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

// A large sample says what it is building and how long each part took: its setup alone can
// take minutes.
PreparedRun prepare_run(const Scene& scene) {
  const SetupEstimate e = estimate_setup(scene);
  const bool talk = e.particles >= 1e5;
  const auto t0 = std::chrono::steady_clock::now();
  auto since = [&t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  if (talk) std::fprintf(stderr, "setup: %s; building the sample\n", describe(e).c_str());
  World w = build_world(scene);
  if (talk) std::fprintf(stderr, "setup: %zu particles, %zu bonds built (%.1f s); finding the stable step\n", w.p.size(),
                         w.bonds.size(), since());
  PreparedRun r = prepare_run(std::move(w), scene);
  if (talk) std::fprintf(stderr, "setup: stable step %.4g s (%s), %.1f s in all\n", r.stable.dt_stable_s,
                         r.stable.method.c_str(), since());
  return r;
}

PreparedRun prepare_run(World world, double dt_fraction, double duration_s) {
  PreparedRun r;
  r.world = std::move(world);
  r.stable = world_stable_step(r.world);
  set_step(r.options, r.stable, dt_fraction, 0, duration_s, SizeLimits{}, "the sample");
  return r;
}

}  // namespace granlab::dem
