// The laboratories behind an inverse study (inverse.h): the wave laboratory averaged over a
// seed block and, for a K_Ic target, the Griffith laboratory, read into one vector of outputs.
//
// K_Ic (only when the study has a K_Ic target): the Griffith laboratory (dem/labs/griffith.h) on a
// regular square array with the evaluation's bond material, flat cracks of the study's lengths,
// and fit_griffith (with a0 and the finite-width correction). Up to the first new break the
// static network is linear and the growth criterion is K_tip >= K_Ic_b, so every strength,
// and with it the fitted macroscopic K_Ic, is exactly proportional to the bond toughness
// K_Ic_b (a0 does not depend on it). One sweep per set of elastic and geometric bond
// parameters therefore gives k = K_Ic / K_Ic_b, and the bond toughness that meets the target
// is derived, K_Ic_b = target / k: it is not a free parameter of the optimiser, and the K_Ic
// target is met by construction at every evaluation (the verification rerun checks it).
// The strengths are stresses of a network whose stiffness all scales with E_b (G_b = E_b / (2
// (1 + nu_b))), so k does not depend on E_b either: sweeps are cached on (nu_b, alpha, beta,
// radius, gap), and evaluations that change only E_b or the deposition reuse them.
#pragma once
#include <array>
#include <functional>
#include <future>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "ensemble/ensemble.h"
#include "inverse/study.h"

namespace granlab::inverse {

// What one evaluation records. "paper": the paper's convention (cycle counting,
// c = 2 L cycles / time); "physical": arrival speeds. E = (E / rho) rho_bulk.
enum Output : int {
  kClPaper, kCsPaper, kNuPaper, kEPaper,
  kClPhysical, kCsPhysical, kNuPhysical, kEPhysical,
  kNBonds, kPorosity, kRhoBulk,
  kKIc,             // macroscopic K_Ic (Pa sqrt(m)) with the bond toughness kBondKIc; NaN without a K_Ic target
  kKIcPerBondKIc,   // k = K_Ic / K_Ic_b (dimensionless); NaN without a K_Ic target
  kBondKIc,         // the bond toughness: derived (target / k) in a study, the scene's in a verification
  kA0,              // the fitted intrinsic flaw half-length a0 (m)
  kPorosityBulk,    // porosity inside a window clear of the walls, floor and free surface (dem/porosity.h)
  kNumOutputs
};
using Outputs = std::array<double, kNumOutputs>;
const std::array<const char*, kNumOutputs>& output_names();

// Scene values of the free parameters (in the study's order) -> outputs averaged over packings.
using Model = std::function<Outputs(const std::vector<double>& x)>;
// One packing: scene values and a deposition seed -> that packing's outputs. The objective
// averages it over a seed block and records the standard error of the mean.
using PackingModel = std::function<Outputs(const std::vector<double>& x, int seed)>;

// The wave laboratory on `scene` with `sets`, averaged over seeds 1..packings (run as
// `threads` says).
Outputs evaluate_wave_lab(const std::string& scene, const std::vector<std::string>& sets, int packings,
                          const ensemble::Options& threads = {});
// The Griffith laboratory of a study on a scene's bond material and radius: the flat-crack
// strengths at the study's crack lengths and the fit of sigma_c = K_Ic / (F sqrt(pi (a + a0))).
struct GriffithLabResult {
  std::vector<double> half_length_m, strength_Pa;
  double width_m = 0;
  double K_Ic_Pa_sqrt_m = 0, a0_m = 0;
  double bond_K_Ic_Pa_sqrt_m = 0;
  std::vector<std::string> diagnostics;
  double wall_s = 0;
};
GriffithLabResult run_griffith_lab(const std::string& scene, const std::vector<std::string>& sets,
                                   const GriffithLabSettings& g);

// The Griffith sweeps of one study, keyed on exactly what k depends on (nu_b, alpha, beta,
// radius, gap, rows and columns; see above). The study's model owns it (wave_lab_model), so
// two studies in one process keep their own. Packings that run side by side on threads share
// it: the first to ask for a key computes it, outside the lock, while the others asking for
// that key wait for its result; different keys compute at the same time. A computation that
// throws hands its error to those waiting and leaves the key unset, so a later call tries
// again.
class GriffithCache {
 public:
  using Key = std::array<double, 6>;
  GriffithLabResult get(const Key& key, const std::function<GriffithLabResult()>& compute);

 private:
  std::mutex mutex_;  // guards results_, never held while computing
  std::map<Key, std::shared_future<GriffithLabResult>> results_;
};

// Outputs of the study's laboratories at the scene values x: the wave laboratory averaged over
// `seeds` (seeds 1..packings in a study) and, with a K_Ic target, the Griffith laboratory.
// derive_bond_toughness: K_Ic_b = target / k (the study); false: the scene's K_Ic_b as set
// (the verification, which passes the derived value as a fixed override). With a cache the
// study's sweep for k is looked up there first.
Outputs evaluate_study(const Study& s, const std::vector<double>& x, const std::vector<int>& seeds,
                       bool derive_bond_toughness = true, GriffithLabResult* griffith_out = nullptr,
                       GriffithCache* cache = nullptr);

// The study's fixed overrides plus "key=value" for each free parameter.
std::vector<std::string> overrides_for(const Study& s, const std::vector<double>& x);
// The DEM model of a study, one packing at a time (evaluate_study on {seed}), with its own
// Griffith cache, shared by the model's copies.
PackingModel wave_lab_model(const Study& s);

}  // namespace granlab::inverse
