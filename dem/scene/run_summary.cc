#include "dem/scene/run_summary.h"

#include <string>

namespace granlab::dem {

nlohmann::json run_summary(const Scene& sc, const World& w, const StableStep& st, const RunOptions& o,
                           const RunResult& r) {
  nlohmann::json j;
  j["scene"] = sc.path;
  j["n_particles"] = w.p.size();
  j["n_bonds"] = w.bonds.count_intact();
  j["porosity"] = w.porosity;
  j["height_m"] = w.height_m;
  j["dt_s"] = o.dt_s;
  j["dt_fraction"] = sc.dt_fraction;
  j["stable_step"] = {{"dt_s", st.dt_stable_s}, {"omega_max_rad_s", st.omega_max},
                      {"omega_gershgorin_rad_s", st.omega_gershgorin}, {"method", st.method}};
  j["steps"] = r.steps_done;
  j["wall_s"] = r.wall_s;
  j["loop_wall_s"] = r.loop_wall_s;  // the step loop alone, without the run's setup
  j["bonds_broken"] = r.bonds_broken;
  j["contact_builds"] = r.contact_builds;
  if (r.plan.reaction_probe) {
    ReactionPeak q = r.reaction_peak;  // every step's, not only the samples'
    nlohmann::json& peak = j["reaction_peak"];
    q.each([&](const char* name, const ReactionExtreme& e) {
      peak[std::string(name).substr(4)][std::string(name).substr(0, 3)] = {{"N_m", e.N_m}, {"time_s", e.time_s}};
    });
  }
  const Ledger& l = r.final_energy;  // the state at the end, whether or not a sample fell there
  if (!l.kinetic.empty() && !r.ledger.shadow.empty()) {
    nlohmann::json& e = j["energy_J_m"];
    for (const LedgerField& field : kLedgerFields)
      if (std::string(field.name) != "shadow") e[field.name] = (l.*field.series)[0];
    e["balance_error"] = l.balance_error(0, r.ledger.shadow[0]);
  }
  return j;
}

}  // namespace granlab::dem
