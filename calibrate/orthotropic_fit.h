// Orthotropic plane stiffness of a packing, fitted through the continuum from wave tests
// along and across the deposition direction.
//
// A deposited fabric is not isotropic: gravity lines the contacts up. An isotropic law
// fitted to vertical waves sees C22 (P) and C66 (S) only, and cannot carry a test across
// the deposition (compare: the DEM sample is 1.10 times stiffer across than along, the
// isotropic law says 0.98). The turned sample (dem::turned_sample) gives the same two tests
// across, so four readings c_dem = (c_l along, c_s along, c_l across, c_s across) fix
// C = (C11, C22, C12, C66) (x across, y along the deposition):
//
//     min over x  sum_i ((c_cont_i(C = x ⊙ C_start) - c_dem_i) / se_i)^2
//
// c_cont: the continuum on each test's own block read by the setups' estimator (along: the
// DEM block, law as is; across: the turned block, the law turned, C11 <-> C22); se_i the
// standard error of the DEM's mean reading over the packings. Four readings, four
// constants. The P and S readings set C22, C11 and C66 directly; C12 enters only through the
// free-sided blocks' lateral (Poisson) motion of their fundamental modes, and so weakly that
// the four readings do not determine it: from readings the continuum made itself with a 1 %
// spread, its standard error is several times its value
// (OrthotropicFit.FourWaveReadingsDoNotDetermineC12). So by default C12 is tied to the
// direct constants at the start law's coupling, C12 = k sqrt(C11 C22) with
// k = nu / (1 - nu) of the isotropic fit (plane strain), and three constants are fitted to
// four readings; `free_c12` fits all four (and reports the undetermined direction).
//
// Start: the isotropic law (C11 = C22 = E'/(1 - nu'^2)..., from E, nu), then fixed-point
// passes on the direct constants, C_jj <- C_jj (c_dem / c_cont)^2 (C66 from the mean of the
// two S ratios), as in continuum_fit.h. At a fixed time step (that of the start law) the
// records are smooth in C and Ceres's central differences apply.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate/continuum_fit.h"

namespace granlab::calibrate {

struct OrthotropicFitOptions {
  double relative_step = 0.02;   // central differences (the estimator's sample-scale steps, continuum_fit.h)
  int fixed_point_passes = 2;
  int max_iterations = 15;
  double function_tolerance = 1e-8;
  double chi2_target = 1e-4;
  double max_dt_fraction = 0.9;  // of a trial law's stable step
  double dt_s = 0.0;             // the fixed step; 0: the along scene's fraction of the start law's
  bool free_c12 = false;         // fit C12 too (undetermined by the four readings: see above)
};

struct ContinuumOrthotropicFit {
  std::optional<Estimate> C11_Pa, C22_Pa, C12_Pa, C66_Pa;  // x across, y along the deposition
  Estimate rho_bulk_kg_m3;
  std::array<double, 4> dem{}, dem_se{};                   // c_l along, c_s along, c_l across, c_s across
  std::array<double, 4> continuum_at_start{}, continuum_at_fit{};
  double dt_s = 0.0;
  int continuum_runs = 0;
  double wall_s = 0.0;
  std::string reading;
  FitSummary summary;
};

// along / across: the DEM's readings per packing (c_l, c_s, rho) in the two directions,
// read as the setups read the continuum; start: the isotropic law to begin from.
ContinuumOrthotropicFit fit_orthotropic_through_continuum(const std::vector<WaveMeasurement>& along,
                                                          const std::vector<WaveMeasurement>& across,
                                                          const ContinuumWaveSetup& along_setup,
                                                          const ContinuumWaveSetup& across_setup,
                                                          const IsotropicConstants& start,
                                                          const OrthotropicFitOptions& options = {});

// The law turned by 90 degrees (C11 <-> C22 with their standard errors): the law of the
// turned sample, its x along the deposition (orthotropic laws, core/law.h).
Law turned(const Law& law);

// The law file (C11..C66 with standard errors, rho_bulk); the fit under provenance.fits["orthotropic_continuum"].
Law law_from_fit(const ContinuumOrthotropicFit& fit, Provenance provenance);
nlohmann::json fit_to_json(const ContinuumOrthotropicFit& fit);

}  // namespace granlab::calibrate
