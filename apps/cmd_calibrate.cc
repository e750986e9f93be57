// granlab calibrate: Ceres fits of DEM results into a law file (docs/cli.md).
//
//   granlab calibrate elastic  FILE [--out LAW.json] [--json]
//   granlab calibrate lattice  FILE [--out LAW.json] [--json]
//   granlab calibrate griffith FILE [--width-m W] [--loss none|huber|cauchy] [--loss-scale S]
//                                   [--regime-tolerance T] [--out LAW.json] [--json]
//   granlab calibrate merge    LAW1 LAW2 [LAW...] [--out LAW.json] [--json]
//
// Each runs as steps: parse, calibrate (calibrate/law.h: load, fit, make the law), print the
// fit, write the law. The law (docs/cli.md schema) goes to --out (temporary file, then
// rename) and, with --json, to stdout as the one JSON object; a human summary always goes to
// stderr. Bad input throws granlab::InputError (exit 2).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "apps/commands.h"
#include "calibrate/elastic.h"
#include "calibrate/griffith.h"
#include "calibrate/lattice.h"
#include "calibrate/law.h"
#include "core/errors.h"
#include "core/law.h"
#include "core/output.h"
#include "core/result_check.h"

namespace granlab::app {
namespace {

namespace cal = granlab::calibrate;

struct Output {
  std::string out;  // law file, empty: none
  bool json = false;
};

std::string fmt(double v, int digits = 6) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

void print_estimate(const char* name, const std::optional<Estimate>& e, const char* unit) {
  std::fprintf(stderr, "  %-16s ", name);
  if (!e) {
    std::fprintf(stderr, "not determined\n");
    return;
  }
  std::string text = fmt(e->value);
  text += e->sigma ? " +- " + fmt(*e->sigma, 3) : " (no standard error)";
  std::fprintf(stderr, "%s %s\n", text.c_str(), unit);
}

void print_diagnostics(const std::vector<std::string>& diagnostics) {
  for (const auto& d : diagnostics) std::fprintf(stderr, "  note: %s\n", d.c_str());
}

// Before any fit: the law file may not be an input, and its folder must take it.
void check_out_path(const std::string& out, const std::vector<std::string>& inputs) {
  if (!out.empty()) output::check_file("--out", out, inputs);
}

void emit(const Law& law, const Output& o) {
  result::check_finite(law_to_json(law), "calibrate");
  if (!o.out.empty()) {
    write_law(o.out, law);
    std::fprintf(stderr, "wrote %s\n", o.out.c_str());
  }
  if (o.json) std::cout << law_to_json(law).dump(2) << std::endl;
}

void print_ignored(const std::vector<std::string>& ignored) {
  if (ignored.empty()) return;
  std::string list;
  for (const auto& c : ignored) list += (list.empty() ? "" : ", ") + c;
  std::fprintf(stderr, "  (columns not used: %s)\n", list.c_str());
}

void run_elastic(const std::string& file, const Output& o) {
  check_out_path(o.out, {file});
  const cal::ElasticCalibration c = cal::calibrate_elastic(file);
  const cal::ElasticFit& fit = c.fit;

  std::fprintf(stderr, "calibrate elastic: %s, %d row(s), weights %s, plane strain\n", file.c_str(),
               fit.n_rows, fit.weights.c_str());
  print_ignored(c.data.ignored_columns);
  print_estimate("c_l (mean)", fit.c_l_m_s, "m/s");
  print_estimate("c_s (mean)", fit.c_s_m_s, "m/s");
  print_estimate("nu", fit.nu, "");
  print_estimate("E/rho", fit.E_over_rho_m2_s2, "m^2/s^2");
  print_estimate("E", fit.E_Pa, "Pa");
  print_estimate("rho_bulk", fit.rho_bulk_kg_m3, "kg/m^3");
  print_diagnostics(fit.summary.diagnostics);
  emit(c.law, o);
}

void run_lattice(const std::string& file, const Output& o) {
  check_out_path(o.out, {file});
  const cal::LatticeCalibration c = cal::calibrate_lattice(file);
  const cal::LatticeFit& fit = c.fit;

  std::fprintf(stderr, "calibrate lattice: %s, %d row(s), %d quasi-static test(s)\n", file.c_str(),
               fit.n_rows, fit.n_static_tests);
  print_ignored(c.data.ignored_columns);
  print_estimate("C11", fit.C11_Pa, "Pa");
  print_estimate("C22", fit.C22_Pa, "Pa");
  print_estimate("C12", fit.C12_Pa, "Pa");
  print_estimate("C66", fit.C66_Pa, "Pa");
  print_estimate("rho_bulk", fit.rho_bulk_kg_m3, "kg/m^3");
  print_diagnostics(fit.summary.diagnostics);
  emit(c.law, o);
}

struct GriffithArgs {
  double width_m = 0.0;  // 0: not given
  std::string loss = "none";
  double loss_scale = 0.05;
  double regime_tolerance = 0.05;
};

void print_model(const cal::StrengthLawFit& m) {
  std::fprintf(stderr, " %s (%d points%s):\n", m.model.c_str(), m.n_points,
               m.rms_log_residual ? (", rms misfit " + fmt(100.0 * *m.rms_log_residual, 3) + " %").c_str()
                                  : "");
  if (m.model.rfind("griffith", 0) == 0) print_estimate("K_Ic", m.K_Ic_Pa_sqrt_m, "Pa m^0.5");
  if (m.model.rfind("power", 0) == 0) {
    print_estimate("A", m.A, "Pa m^m");
    print_estimate("m", m.m, "");
  }
  if (m.model == "griffith" || m.model == "power_a0") print_estimate("a0", m.a0_m, "m");
  if (m.model == "point_stress") {
    print_estimate("C", m.C_Pa, "Pa");
    print_estimate("r", m.r_m, "m");
  }
  print_diagnostics(m.summary.diagnostics);
}

void run_griffith(const std::string& file, const GriffithArgs& g, const Output& o) {
  check_out_path(o.out, {file});
  cal::GriffithOptions options;
  options.loss = g.loss == "huber" ? cal::RobustLoss::kHuber
               : g.loss == "cauchy" ? cal::RobustLoss::kCauchy
                                    : cal::RobustLoss::kNone;
  options.loss_scale = g.loss_scale;
  options.regime_tolerance = g.regime_tolerance;
  const cal::GriffithCalibration c =
      cal::calibrate_griffith(file, g.width_m > 0.0 ? std::optional<double>(g.width_m) : std::nullopt, options);
  const cal::GriffithFit& fit = c.fit;

  std::fprintf(stderr, "calibrate griffith: %s, %d row(s), %s, loss %s\n", file.c_str(), fit.n_rows,
               fit.finite_width ? "Feddersen width correction" : "no width correction",
               g.loss.c_str());
  print_ignored(c.data.ignored_columns);
  for (const auto* m : {&fit.griffith, &fit.griffith_pure, &fit.power, &fit.power_a0, &fit.point_stress}) print_model(*m);
  if (fit.regime)
    std::fprintf(stderr,
                 " Griffith regime: pure law within %s %% from a = %s m (%d points, K_Ic %s Pa m^0.5 "
                 "refitted there, worst %s %%)\n",
                 fmt(100.0 * options.regime_tolerance, 3).c_str(),
                 fmt(fit.regime->min_half_length_m).c_str(), fit.regime->n_points,
                 fmt(fit.regime->K_Ic_Pa_sqrt_m).c_str(),
                 fmt(100.0 * fit.regime->max_relative_error, 3).c_str());
  print_diagnostics(fit.diagnostics);
  emit(c.law, o);
}

void run_merge(const std::vector<std::string>& files, const Output& o) {
  check_out_path(o.out, files);
  const Law law = cal::merge_law_files(files);
  std::fprintf(stderr, "calibrate merge: %zu laws\n", files.size());
  print_estimate("E", law.E_Pa, "Pa");
  print_estimate("nu", law.nu, "");
  print_estimate("rho_bulk", law.rho_bulk_kg_m3, "kg/m^3");
  print_estimate("K_Ic", law.K_Ic_Pa_sqrt_m, "Pa m^0.5");
  print_estimate("a0", law.a0_m, "m");
  if (law.C11_Pa || law.C22_Pa || law.C66_Pa) {
    print_estimate("C11", law.C11_Pa, "Pa");
    print_estimate("C22", law.C22_Pa, "Pa");
    print_estimate("C12", law.C12_Pa, "Pa");
    print_estimate("C66", law.C66_Pa, "Pa");
  }
  emit(law, o);
}

void add_output(CLI::App* cmd, Output* o) {
  cmd->add_option("--out", o->out, "write the law file here (JSON; temporary file, then rename)");
  cmd->add_flag("--json", o->json, "print the law as one JSON object on stdout");
}

}  // namespace

void register_calibrate(CLI::App& app) {
  auto* cmd = app.add_subcommand("calibrate", "Ceres fits of DEM results into a law file, with standard errors");
  cmd->require_subcommand(1, 1);

  // Shared by the callbacks; CLI11 keeps the subcommands alive as long as `app`.
  auto file = std::make_shared<std::string>();
  auto files = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<Output>();
  auto g = std::make_shared<GriffithArgs>();

  auto* elastic = cmd->add_subcommand(
      "elastic", "nu, E/rho, E of a random packing from wave speeds (CSV: c_l_m_s,c_s_m_s,rho_bulk_kg_m3)");
  elastic->add_option("FILE", *file, "CSV of physical wave speeds, one row per packing or seed")->required();
  add_output(elastic, out.get());
  elastic->callback([file, out] { run_elastic(*file, *out); });

  auto* lattice = cmd->add_subcommand(
      "lattice",
      "C11, C22, C66 (and C12 from uniaxial-strain tests) of a square lattice "
      "(CSV: c_lx_m_s,c_ly_m_s,c_s_m_s,rho_bulk_kg_m3[,strain_yy,stress_xx_Pa])");
  lattice->add_option("FILE", *file, "CSV of physical wave speeds along the lattice axes")->required();
  add_output(lattice, out.get());
  lattice->callback([file, out] { run_lattice(*file, *out); });

  auto* griffith = cmd->add_subcommand(
      "griffith", "K_Ic and a0 (and a free-exponent law) from strength against crack half-length "
                  "(CSV: half_length_m,strength_Pa[,width_m])");
  griffith->add_option("FILE", *file, "CSV of strengths")->required();
  griffith->add_option("--width-m", g->width_m,
                       "strip width for the Feddersen correction sqrt(sec(pi a/W)), when the CSV has "
                       "no width_m column")
      ->check(CLI::PositiveNumber);
  griffith->add_option("--loss", g->loss, "robust loss on the log residuals")
      ->check(CLI::IsMember({"none", "huber", "cauchy"}))
      ->capture_default_str();
  griffith->add_option("--loss-scale", g->loss_scale,
                       "robust loss scale in log-strength units (0.05: about 5 %)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  griffith->add_option("--regime-tolerance", g->regime_tolerance,
                       "relative misfit within which the pure Griffith law counts as holding")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  add_output(griffith, out.get());
  griffith->callback([file, g, out] { run_griffith(*file, *g, *out); });

  auto* merge = cmd->add_subcommand(
      "merge", "combine law files (an elastic or lattice law and a Griffith law) into one");
  merge->add_option("LAWS", *files, "law files; each quantity may come from one of them only")
      ->required()
      ->expected(2, -1);
  add_output(merge, out.get());
  merge->callback([files, out] { run_merge(*files, *out); });
}

}  // namespace granlab::app
