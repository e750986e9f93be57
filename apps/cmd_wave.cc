// granlab wave SCENE [--set key=value]... [--out DIR] [--json]
// The P and S tests on one sample (lab/wave_report.h). Steps: parse, run, print the JSON
// (--json) or a summary table.
#include <cstdio>
#include <iostream>
#include <memory>

#include "apps/commands.h"
#include "core/errors.h"
#include "core/output.h"
#include "core/result_check.h"
#include "lab/wave_report.h"

namespace granlab::app {

namespace {
struct WaveArgs {
  std::string scene, out;
  std::vector<std::string> sets;
  bool json = false;
  bool frames = false;  // ParaView frames of both tests in --out
};

void print_summary(const dem::WaveLabResult& r) {
  std::fprintf(stderr,
               "%zu disks, %zu bonds, porosity %.3f (bulk %.3f), height %.2f mm\n"
               "physical (arrival):   c_l %.0f m/s  c_s %.0f m/s  nu %.3f  E/rho %.3g m2/s2  E %.3g Pa\n"
               "spectrum (4L/T):      c_l %.0f m/s  c_s %.0f m/s\n"
               "paper convention:     c_l %.0f m/s  c_s %.0f m/s  nu %.3f  E/rho %.3g m2/s2\n",
               r.n_particles, r.n_bonds, r.porosity, r.porosity_bulk, r.height_m * 1e3, r.physical.c_l_m_s, r.physical.c_s_m_s,
               r.physical.nu, r.physical.E_over_rho_m2_s2, r.E_Pa, r.spectral.c_l_m_s, r.spectral.c_s_m_s,
               r.paper.c_l_m_s, r.paper.c_s_m_s, r.paper.nu, r.paper.E_over_rho_m2_s2);
}
}  // namespace

void register_wave(CLI::App& app) {
  auto a = std::make_shared<WaveArgs>();
  auto* cmd = app.add_subcommand("wave", "P and S tests on one sample: wave speeds and macroscopic constants");
  cmd->add_option("scene", a->scene, "scene file (TOML)")->required();
  cmd->add_option("--set", a->sets, "override a scene key: dotted.key=value");
  cmd->add_option("--out", a->out, "directory for the figures (PNG)");
  cmd->add_flag("--json", a->json, "print one JSON object on stdout");
  cmd->add_flag("--frames", a->frames, "ParaView frames of both tests in --out (wave_p.xmf, wave_s.xmf; [output] frame_every)");
  cmd->callback([a] {
    if (!a->out.empty()) output::check_dir("--out", a->out, {a->scene});
    if (a->frames && a->out.empty()) throw InputError("--frames: needs --out DIR, the folder the frames go to");
    const lab::WaveReport w = lab::run_wave_report(a->scene, a->sets, a->out, a->frames);
    result::check_finite(w.json, "wave");
    if (a->json) std::cout << w.json.dump(2) << "\n";
    else print_summary(w.result);
  });
}

}  // namespace granlab::app
