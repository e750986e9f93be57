// What a run reports (docs/cli.md, "granlab run"), as a typed result: the sample, the step,
// the stable-step analysis, the counts, the reaction's extremes and the energy ledger's final
// state. Its numbers are declared once, by their dotted names, in for_each_entry: the JSON
// writer at the edge (results/run.h), the finite check and the sweep's columns all walk it.
#pragma once
#include <cstddef>
#include <string>
#include <type_traits>

#include "dem/scene/scene_file.h"
#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "dem/world.h"

namespace granlab::dem {

struct RunSummary {
  std::string scene;
  std::size_t n_particles = 0, n_bonds = 0;  // intact bonds at the end
  double porosity = 0, height_m = 0, dt_s = 0, dt_fraction = 0;
  StableStep stable;
  std::size_t steps = 0;
  double wall_s = 0, loop_wall_s = 0;  // loop_wall_s: the step loop alone, without the setup
  std::size_t bonds_broken = 0, contact_builds = 0;
  bool stopped_on_break = false;
  bool has_reaction = false;  // a reaction probe ran
  ReactionPeak reaction_peak;  // every step's extremes, not only the samples'
  bool has_energy = false;     // the ledger has a final state
  Ledger final_energy;         // one entry: the state after the last step
  double balance_error = 0;    // of the final state against the first shadow energy
};

RunSummary run_summary(const Scene& sc, const World& w, const StableStep& st, const RunOptions& o, const RunResult& r);

// Calls f(name, value) for every entry of the summary, names dotted by nesting
// ("stable_step.dt_s", "reaction_peak.x.max.N_m", "energy_J_m.kinetic"), values as their type
// (std::size_t counts, double measures, std::string texts); entries a run did not have (no
// reaction probe, no ledger) are left out.
template <class F>
void for_each_entry(const RunSummary& s, F&& f) {
  f("scene", s.scene);
  f("n_particles", s.n_particles);
  f("n_bonds", s.n_bonds);
  f("porosity", s.porosity);
  f("height_m", s.height_m);
  f("dt_s", s.dt_s);
  f("dt_fraction", s.dt_fraction);
  f("stable_step.dt_s", s.stable.dt_stable_s);
  f("stable_step.omega_max_rad_s", s.stable.omega_max);
  f("stable_step.omega_gershgorin_rad_s", s.stable.omega_gershgorin);
  f("stable_step.method", s.stable.method);
  f("steps", s.steps);
  f("wall_s", s.wall_s);
  f("loop_wall_s", s.loop_wall_s);
  f("bonds_broken", s.bonds_broken);
  f("contact_builds", s.contact_builds);
  if (s.has_reaction) {
    ReactionPeak q = s.reaction_peak;
    q.each([&](const char* name, const ReactionExtreme& e) {
      // "max_x" -> "reaction_peak.x.max"
      const std::string at = "reaction_peak." + std::string(name).substr(4) + "." + std::string(name).substr(0, 3);
      f((at + ".N_m").c_str(), e.N_m);
      f((at + ".time_s").c_str(), e.time_s);
    });
  }
  if (s.has_energy) {
    for (const LedgerField& field : kLedgerFields)
      if (std::string(field.name) != "shadow") f(("energy_J_m." + std::string(field.name)).c_str(), (s.final_energy.*field.series)[0]);
    f("energy_J_m.balance_error", s.balance_error);
  }
}

// An entry's dotted name as a JSON pointer: "stable_step.dt_s" -> "/stable_step/dt_s".
inline std::string entry_pointer(const char* name) {
  std::string at = std::string("/") + name;
  for (char& c : at)
    if (c == '.') c = '/';
  return at;
}

// ResultError naming the entry when a number of the summary is not finite.
void check_finite(const RunSummary& s);

}  // namespace granlab::dem
