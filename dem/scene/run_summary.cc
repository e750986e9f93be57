#include "dem/scene/run_summary.h"

#include <cmath>
#include <string>

#include "core/errors.h"
#include "core/format.h"

namespace granlab::dem {

RunSummary run_summary(const Scene& sc, const World& w, const StableStep& st, const RunOptions& o,
                       const RunResult& r) {
  RunSummary s;
  s.scene = sc.path;
  s.n_particles = w.p.size();
  s.n_bonds = w.bonds.count_intact();
  s.porosity = w.porosity;
  s.height_m = w.height_m;
  s.dt_s = o.dt_s;
  s.dt_fraction = sc.dt_fraction;
  s.stable = st;
  s.steps = r.steps_done;
  s.wall_s = r.wall_s;
  s.loop_wall_s = r.loop_wall_s;
  s.bonds_broken = r.bonds_broken;
  s.contact_builds = r.contact_builds;
  s.stopped_on_break = r.stopped_on_break;
  s.has_reaction = r.plan.reaction_probe;
  s.reaction_peak = r.reaction_peak;
  const Ledger& l = r.final_energy;  // the state at the end, whether or not a sample fell there
  s.has_energy = !l.kinetic.empty() && !r.ledger.shadow.empty();
  if (s.has_energy) {
    s.final_energy = l;
    s.balance_error = l.balance_error(0, r.ledger.shadow[0]);
  }
  return s;
}

void check_finite(const RunSummary& s) {
  for_each_entry(s, [](const char* name, const auto& v) {
    if constexpr (std::is_floating_point_v<std::decay_t<decltype(v)>>)
      if (!std::isfinite(v))
        throw ResultError("run: the result " + entry_pointer(name) + " is " + short_number(v) +
                          ", not a finite number; nothing is reported");
  });
}

}  // namespace granlab::dem
