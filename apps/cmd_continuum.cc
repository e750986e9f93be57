// granlab continuum LAW.json SCENE [--set key=value]... [--json]
// The continuum end-to-end check (docs/physics.md section 7): the fitted law on the DEM
// experiment's geometry and boundary conditions. Steps: parse, run (continuum::run_files),
// print the whole JSON (--json) or all of it but the region histories.
#include <iostream>
#include <memory>

#include "apps/commands.h"
#include "continuum/report.h"
#include "core/output.h"
#include "core/result_check.h"
#include "core/xdmf.h"

namespace granlab::app {

namespace {

struct ContinuumOptions {
  std::string law_file, scene_file;
  std::vector<std::string> sets;
  bool json = false;
  std::string frames;  // F.xmf: ParaView frames of a wave run
};

void run(const ContinuumOptions& o) {
  if (!o.frames.empty()) {
    output::check_file("--frames", xdmf::index_path(o.frames), {o.law_file, o.scene_file});
    output::check_file("--frames (its data)", xdmf::frames_path(o.frames), {o.law_file, o.scene_file});
  }
  nlohmann::json out = continuum::run_files(o.law_file, o.scene_file, o.sets, o.frames);
  result::check_finite(out, "continuum");
  if (o.json) {
    std::cout << out.dump() << "\n";
    return;
  }
  out.erase("regions");
  std::cout << out.dump(2) << "\n";
}

}  // namespace

void register_continuum(CLI::App& app) {
  auto o = std::make_shared<ContinuumOptions>();
  auto* cmd = app.add_subcommand("continuum", "The continuum solver (explicit plane FEM) on the DEM experiment");
  cmd->add_option("LAW", o->law_file, "law file (JSON: E_Pa, nu or C_Pa {C11, C22, C12, C66}; rho_bulk_kg_m3; K_Ic_Pa_sqrt_m)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("SCENE", o->scene_file, "continuum scene (TOML, e.g. data/continuum/wave_p.toml)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", o->sets, "override a scene key: dotted.key=value (repeatable)")->allow_extra_args(false);
  cmd->add_flag("--json", o->json, "print one JSON object on stdout");
  cmd->add_option("--frames", o->frames, "ParaView frames of a wave run: F.xmf and F.frames.h5 ([output] frame_every)");
  cmd->callback([o] { run(*o); });
}

}  // namespace granlab::app
