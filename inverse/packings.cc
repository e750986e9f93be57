#include "inverse/packings.h"

#include <cmath>

#include "ensemble/ensemble.h"

namespace granlab::inverse {

PerSeed run_seeds(const PackingModel& model, const std::vector<double>& x, const std::vector<int>& seeds,
                  const ensemble::Options& threads) {
  const auto results = ensemble::run_all(
      seeds.size(),
      [&](std::size_t i) {
        const Outputs y = model(x, seeds[i]);
        return std::vector<double>(y.begin(), y.end());
      },
      threads);
  PerSeed out;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    Outputs y;
    y.fill(std::nan(""));
    const auto& r = results[i];
    if (r.ok)
      for (int j = 0; j < kNumOutputs; ++j) y[j] = r.values[j];
    out.y.push_back(y);
    out.failure.push_back(r.ok ? "" : "seed " + std::to_string(seeds[i]) + ": " + r.kind + ": " + r.message);
  }
  return out;
}

void average_packings(const PackingModel& model, const std::vector<double>& x, const SeedBlock& block,
                      Evaluation& e, const ensemble::Options& threads) {
  std::vector<int> seeds;
  for (int i = 0; i < block.count; ++i) seeds.push_back(block.first + i);
  const PerSeed per = run_seeds(model, x, seeds, threads);
  e.se.fill(std::nan(""));
  for (const auto& f : per.failure)
    if (!f.empty()) {
      e.failed = true;
      e.failure = f;
      e.y.fill(std::nan(""));
      return;
    }
  // The mean in seed order (as evaluate_study forms it); an output every packing gives alike
  // (the derived K_Ic fields) is that value exactly, with standard error 0.
  const double n = double(block.count);
  for (int j = 0; j < kNumOutputs; ++j) {
    bool alike = true;
    double mean = 0;
    for (const auto& y : per.y) {
      mean += y[j] / n;
      alike = alike && y[j] == per.y.front()[j];
    }
    if (alike) {
      e.y[j] = per.y.front()[j];
      e.se[j] = std::isfinite(e.y[j]) ? 0.0 : std::nan("");
      continue;
    }
    e.y[j] = mean;
    if (block.count > 1) {
      double ss = 0;
      for (const auto& y : per.y) ss += (y[j] - mean) * (y[j] - mean);
      e.se[j] = std::sqrt(ss / (n - 1) / n);
    }
  }
}

}  // namespace granlab::inverse
