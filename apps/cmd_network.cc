// granlab network SCENE [--set key=value]... [--window bulk|full] [--json]
// The analytic elastic model of the scene's bond network (network/report.h): the affine,
// Rayleigh-Ritz and exact plane stiffness of a window of the sample. Steps: parse, compute,
// print the JSON (--json) or a summary table.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "apps/commands.h"
#include "core/result_check.h"
#include "network/report.h"

namespace granlab::app {

namespace {
struct NetworkArgs {
  std::string scene, window = "bulk";
  std::vector<std::string> sets;
  bool json = false;
  bool no_uniaxial = false;
};

void print_row(const char* name, const nlohmann::json& e) {
  // The ratio to the exact estimate, or "-" where it is not defined (an exact entry at round-off).
  const auto ratio = [&](const char* k) {
    char buf[16] = "-";
    if (!e.contains("over_exact")) return std::string("1");  // the exact row itself
    if (e["over_exact"][k].is_number())
      std::snprintf(buf, sizeof buf, "%.3f", e["over_exact"][k].get<double>());
    return std::string(buf);
  };
  std::fprintf(stderr, "%-7s C11 %9.4g  C22 %9.4g  C12 %9.4g  C66 %9.4g Pa  (/exact %s %s %s %s)  E_x %9.4g  E_y %9.4g Pa\n",
               name, e["C11_Pa"].get<double>(), e["C22_Pa"].get<double>(), e["C12_Pa"].get<double>(),
               e["C66_Pa"].get<double>(), ratio("C11").c_str(), ratio("C22").c_str(), ratio("C12").c_str(),
               ratio("C66").c_str(), e["E_x_Pa"].get<double>(), e["E_y_Pa"].get<double>());
}

void print_summary(const nlohmann::json& j) {
  std::fprintf(stderr,
               "window %s: %d disks own its cells (%d boundary, %d free, %d floating; %d surface cells %s), %.4g mm2, "
               "%.1f bonds, coordination %.3f\n",
               j["window"].get<std::string>().c_str(), j["n_inside"].get<int>(), j["n_boundary"].get<int>(),
               j["n_free"].get<int>(), j["n_floating"].get<int>(), j["n_on_box"].get<int>(),
               j["window"] == "full" ? "kept" : "left out",
               j["window_m"]["area_m2"].get<double>() * 1e6, j["weighted_bonds"].get<double>(),
               j["coordination"].get<double>());
  print_row("affine", j["affine"]);
  print_row("local", j["local"]);
  print_row("ritz", j["ritz"]);
  print_row("exact", j["exact"]);
  const auto& u = j["dem_uniaxial"];
  if (u.is_object() && u["along_y"].is_object() && u["across_x"].is_object())
    std::fprintf(stderr, "DEM uniaxial (whole sample): along y %.4g Pa (gauge %.4g), across x %.4g Pa (gauge %.4g)\n",
                 u["along_y"]["stiffness_Pa"].get<double>(), u["along_y"]["gauge_stiffness_Pa"].get<double>(),
                 u["across_x"]["stiffness_Pa"].get<double>(), u["across_x"]["gauge_stiffness_Pa"].get<double>());
}
}  // namespace

void register_network(CLI::App& app) {
  auto a = std::make_shared<NetworkArgs>();
  auto* cmd = app.add_subcommand("network", "Analytic elastic model of the bond network: affine, Rayleigh-Ritz and exact stiffness");
  cmd->add_option("scene", a->scene, "scene file (TOML)")->required();
  cmd->add_option("--set", a->sets, "override a scene key: dotted.key=value");
  cmd->add_option("--window", a->window,
                  "the measuring window: bulk (the cells of the particles in the deposit's bulk window) or full (the whole "
                  "sample as a body)");
  cmd->add_flag("--json", a->json, "print one JSON object on stdout");
  cmd->add_flag("--no-uniaxial", a->no_uniaxial, "skip the static DEM uniaxial tests printed beside the model");
  cmd->callback([a] {
    const network::NetworkReport r = network::network_report(a->scene, a->sets, a->window, !a->no_uniaxial);
    result::check_finite(r.json, "network");
    if (a->json) std::cout << r.json.dump(2) << "\n";
    else print_summary(r.json);
  });
}

}  // namespace granlab::app
