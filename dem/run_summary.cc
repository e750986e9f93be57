#include "dem/run_summary.h"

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
  const Ledger& l = r.ledger;
  if (!l.kinetic.empty()) {
    const std::size_t k = l.kinetic.size() - 1;
    j["energy_J_m"] = {{"kinetic", l.kinetic[k]}, {"bond", l.bond[k]}, {"contact", l.contact[k]},
                       {"gravity", l.gravity[k]}, {"drive_work", l.drive_work[k]}, {"damping", l.damping[k]},
                       {"contact_loss", l.contact_loss[k]}, {"released", l.released[k]},
                       {"balance_error", l.balance_error(k)}};
  }
  return j;
}

}  // namespace granlab::dem
