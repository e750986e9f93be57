// One evaluation's packings: the per-packing model on each seed of a block, spread over the
// ranks (ensemble/ensemble.h), then the mean and its standard error formed in seed order on
// every rank, so the numbers are the serial run's bit for bit whatever the number of ranks.
//
// A packing that fails (an unstable run, a result that is not finite, any error) makes the
// evaluation a failed one (docs/physics.md section 9, "Failed evaluations"): its outputs are
// NaN, so its objective is the penalty kFailedObjective, and `failure` names the first failing
// seed and why. The study goes on; the failure is cached, logged and counted.
#pragma once
#include <string>
#include <vector>

#include "ensemble/ensemble.h"
#include "inverse/inverse.h"
#include "inverse/laboratories.h"

namespace granlab::inverse {

// What objective_of gives an evaluation whose outputs are not finite.
constexpr double kFailedObjective = 1e30;

// The mean over `block` (y, se, failed, failure of `e`; x, stage, seeds are the caller's).
void average_packings(const PackingModel& model, const std::vector<double>& x, const SeedBlock& block,
                      Evaluation& e, const ensemble::Options& threads = {});

// Each seed's outputs, or its failure ("seed S: kind: message"), in the order given.
struct PerSeed {
  std::vector<Outputs> y;
  std::vector<std::string> failure;  // "" for a seed that ran
};
PerSeed run_seeds(const PackingModel& model, const std::vector<double>& x, const std::vector<int>& seeds,
                  const ensemble::Options& threads = {});

}  // namespace granlab::inverse
