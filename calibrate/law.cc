#include "calibrate/law.h"

#include <ctime>
#include <utility>

#include "core/sha256.h"
#include "core/errors.h"

#ifndef GRANLAB_VERSION
#define GRANLAB_VERSION "unknown"
#endif

namespace granlab::calibrate {

using nlohmann::json;

namespace {

json estimate_json(const std::optional<Estimate>& e) {
  if (!e) return nullptr;
  json j = {{"value", e->value}};
  if (e->sigma) j["sigma"] = *e->sigma;
  return j;
}

json summary_json(const FitSummary& s) {
  json j = {{"converged", s.converged},   {"iterations", s.iterations},
            {"n_residuals", s.n_residuals}, {"n_parameters", s.n_parameters},
            {"rank", s.rank},             {"chi2", s.chi2},
            {"sigma_basis", s.sigma_basis}, {"diagnostics", s.diagnostics}};
  if (s.reduced_chi2) j["reduced_chi2"] = *s.reduced_chi2;
  return j;
}

void put(json& j, const char* key, const std::optional<Estimate>& e) {
  if (e) j[key] = estimate_json(e);
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// A law a calibration writes carries every constant its fit is for: one without them is no
// law, and the continuum would fail on it much later. Missing constants come from the data
// (too few rows, speeds no isotropic solid has), so this is bad input naming the file, the
// missing constants and the fit's own diagnostics that say why.
void require_constants(const Law& law, const std::string& path, const char* fit,
                       const std::vector<std::pair<const char*, std::optional<Estimate> Law::*>>& needed) {
  std::string missing;
  for (const auto& [key, field] : needed)
    if (!(law.*field)) missing += (missing.empty() ? "" : ", ") + std::string(key);
  if (missing.empty()) {
    law_from_json(law_to_json(law), path + " (the fitted law)");  // every value in its range
    return;
  }
  std::string why;
  for (const auto& d : law.diagnostics) why += "\n  " + d;
  throw InputError(path + ": the " + fit + " fit of these rows does not determine " + missing +
                   "; no law is written" + (why.empty() ? "" : ", because:" + why));
}

}  // namespace

Provenance make_provenance(const std::string& input_path, const std::string& kind,
                           const std::vector<long long>& seeds) {
  Provenance p;
  p.inputs.push_back({input_path, sha256_file(input_path), kind});
  p.granlab_version = GRANLAB_VERSION;
  p.date_utc = utc_now();
  p.seeds = seeds;
  return p;
}

json fit_to_json(const ElasticFit& f) {
  json j = {{"n_rows", f.n_rows}, {"weights", f.weights}, {"summary", summary_json(f.summary)},
            {"model", "isotropic plane strain: c_s^2 = (E/rho)/(2(1+nu)), "
                      "c_l^2 = c_s^2 2(1-nu)/(1-2nu); physical speeds"}};
  put(j, "nu", f.nu);
  put(j, "E_over_rho_m2_s2", f.E_over_rho_m2_s2);
  put(j, "E_Pa", f.E_Pa);
  put(j, "rho_bulk_kg_m3", f.rho_bulk_kg_m3);
  put(j, "c_l_m_s", f.c_l_m_s);
  put(j, "c_s_m_s", f.c_s_m_s);
  if (f.speed_correlation) j["speed_correlation"] = *f.speed_correlation;
  return j;
}

json fit_to_json(const LatticeFit& f) {
  json j = {{"n_rows", f.n_rows}, {"n_static_tests", f.n_static_tests},
            {"summary", summary_json(f.summary)}};
  put(j, "C11_Pa", f.C11_Pa);
  put(j, "C22_Pa", f.C22_Pa);
  put(j, "C12_Pa", f.C12_Pa);
  put(j, "C66_Pa", f.C66_Pa);
  put(j, "rho_bulk_kg_m3", f.rho_bulk_kg_m3);
  return j;
}

json fit_to_json(const GriffithFit& f) {
  auto model = [](const StrengthLawFit& m) {
    json j = {{"n_points", m.n_points}, {"summary", summary_json(m.summary)}};
    put(j, "K_Ic_Pa_sqrt_m", m.K_Ic_Pa_sqrt_m);
    put(j, "A_Pa_m_m", m.A);
    put(j, "m", m.m);
    put(j, "a0_m", m.a0_m);
    put(j, "C_Pa", m.C_Pa);
    put(j, "r_m", m.r_m);
    if (m.rms_log_residual) j["rms_log_residual"] = *m.rms_log_residual;
    return j;
  };
  json j = {{"n_rows", f.n_rows},
            {"finite_width", f.finite_width},
            {"residuals", "log strength (relative misfit), unit weights"},
            {"models",
             {{"griffith", model(f.griffith)},
              {"griffith_pure", model(f.griffith_pure)},
              {"power", model(f.power)},
              {"power_a0", model(f.power_a0)},
              {"point_stress", model(f.point_stress)}}},
            {"diagnostics", f.diagnostics}};
  if (f.regime)
    j["griffith_regime"] = {{"min_half_length_m", f.regime->min_half_length_m},
                            {"K_Ic_Pa_sqrt_m", f.regime->K_Ic_Pa_sqrt_m},
                            {"n_points", f.regime->n_points},
                            {"max_relative_error", f.regime->max_relative_error},
                            {"rule", "pure Griffith, K_Ic refitted on a >= min_half_length_m"}};
  return j;
}

Law law_from_fit(const ElasticFit& fit, Provenance provenance) {
  Law law;
  law.E_Pa = fit.E_Pa;
  law.nu = fit.nu;
  law.rho_bulk_kg_m3 = fit.rho_bulk_kg_m3;
  law.diagnostics = fit.summary.diagnostics;
  law.provenance = std::move(provenance);
  law.provenance.fits["elastic"] = fit_to_json(fit);
  return law;
}

Law law_from_fit(const LatticeFit& fit, Provenance provenance) {
  Law law;
  law.C11_Pa = fit.C11_Pa;
  law.C22_Pa = fit.C22_Pa;
  law.C12_Pa = fit.C12_Pa;
  law.C66_Pa = fit.C66_Pa;
  law.rho_bulk_kg_m3 = fit.rho_bulk_kg_m3;
  law.diagnostics = fit.summary.diagnostics;
  law.provenance = std::move(provenance);
  law.provenance.fits["lattice"] = fit_to_json(fit);
  return law;
}

Law law_from_fit(const GriffithFit& fit, Provenance provenance) {
  Law law;
  law.K_Ic_Pa_sqrt_m = fit.griffith.K_Ic_Pa_sqrt_m;
  law.a0_m = fit.griffith.a0_m;
  law.diagnostics = fit.diagnostics;
  law.diagnostics.insert(law.diagnostics.end(), fit.griffith.summary.diagnostics.begin(),
                         fit.griffith.summary.diagnostics.end());
  law.provenance = std::move(provenance);
  law.provenance.fits["griffith"] = fit_to_json(fit);
  return law;
}

Law merge_laws(const std::vector<Law>& laws, const std::vector<std::string>& names) {
  Law out;
  out.provenance.granlab_version = GRANLAB_VERSION;
  out.provenance.date_utc = utc_now();
  const std::vector<LawQuantity>& quantities = law_quantities();
  std::vector<std::string> owner(quantities.size());
  for (std::size_t i = 0; i < laws.size(); ++i) {
    const Law& l = laws[i];
    if (l.convention != out.convention)
      throw InputError(names[i] + ": key 'convention': '" + l.convention + "'; allowed: plane_strain");
    for (std::size_t q = 0; q < quantities.size(); ++q) {
      const auto field = quantities[q].field;
      if (!(l.*field)) continue;
      if (out.*field)
        throw InputError(names[i] + ": key '" + quantities[q].key + "' is also given by " + owner[q] +
                         "; a merged law takes each quantity from one law");
      out.*field = l.*field;
      owner[q] = names[i];
    }
    out.diagnostics.insert(out.diagnostics.end(), l.diagnostics.begin(), l.diagnostics.end());
    auto& p = out.provenance;
    p.inputs.insert(p.inputs.end(), l.provenance.inputs.begin(), l.provenance.inputs.end());
    p.seeds.insert(p.seeds.end(), l.provenance.seeds.begin(), l.provenance.seeds.end());
    for (const auto& item : l.provenance.fits.items()) {
      if (p.fits.contains(item.key()))
        throw InputError(names[i] + ": key 'provenance.fits." + item.key() +
                         "' is also given by another law");
      p.fits[item.key()] = item.value();
    }
    if (!l.provenance.note.empty()) p.note += (p.note.empty() ? "" : "; ") + l.provenance.note;
  }
  if ((out.E_Pa || out.nu) && (out.C11_Pa || out.C22_Pa || out.C12_Pa || out.C66_Pa))
    throw InputError("merge: the laws give both isotropic (E_Pa, nu) and lattice (C_Pa) constants; "
                     "a law is one or the other");
  return out;
}

ElasticCalibration calibrate_elastic(const std::string& csv_path) {
  ElasticCalibration c;
  c.data = read_elastic_csv(csv_path);
  c.fit = fit_elastic(c.data.rows);
  c.law = law_from_fit(c.fit, make_provenance(csv_path, "elastic", c.data.seeds));
  require_constants(c.law, csv_path, "elastic",
                    {{"E_Pa", &Law::E_Pa}, {"nu", &Law::nu}, {"rho_bulk_kg_m3", &Law::rho_bulk_kg_m3}});
  return c;
}

LatticeCalibration calibrate_lattice(const std::string& csv_path) {
  LatticeCalibration c;
  c.data = read_lattice_csv(csv_path);
  c.fit = fit_lattice(c.data.rows);
  c.law = law_from_fit(c.fit, make_provenance(csv_path, "lattice", c.data.seeds));
  require_constants(c.law, csv_path, "lattice",
                    {{"C_Pa.C11", &Law::C11_Pa}, {"C_Pa.C22", &Law::C22_Pa}, {"C_Pa.C12", &Law::C12_Pa},
                     {"C_Pa.C66", &Law::C66_Pa}, {"rho_bulk_kg_m3", &Law::rho_bulk_kg_m3}});
  return c;
}

const char* to_string(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::kNone: return "none";
    case RobustLoss::kHuber: return "huber";
    case RobustLoss::kCauchy: return "cauchy";
  }
  return "?";
}

GriffithCalibration calibrate_griffith(const std::string& csv_path, std::optional<double> width_m,
                                       const GriffithOptions& options) {
  GriffithCalibration c;
  c.data = read_griffith_csv(csv_path, width_m);
  c.fit = fit_griffith(c.data.rows, options);
  c.law = law_from_fit(c.fit, make_provenance(csv_path, "griffith", c.data.seeds));
  c.law.provenance.fits["griffith"]["loss"] = {{"kind", to_string(options.loss)}, {"scale_log", options.loss_scale}};
  require_constants(c.law, csv_path, "griffith", {{"K_Ic_Pa_sqrt_m", &Law::K_Ic_Pa_sqrt_m}, {"a0_m", &Law::a0_m}});
  return c;
}

Law merge_law_files(const std::vector<std::string>& paths) {
  std::vector<Law> laws;
  for (const auto& f : paths) laws.push_back(read_law(f));
  Law law = merge_laws(laws, paths);
  for (const auto& f : paths) law.provenance.inputs.push_back({f, sha256_file(f), "law"});
  return law;
}

}  // namespace granlab::calibrate
