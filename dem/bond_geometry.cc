#include "dem/bond_geometry.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace granlab::dem {

namespace {

// One draw of a positive quantity with this mean and coefficient of variation.
double draw(Spread kind, double mean, double cv, std::mt19937_64& rng) {
  if (kind == Spread::kNone || !(cv > 0)) return mean;
  switch (kind) {
    case Spread::kUniform: {
      const double h = std::sqrt(3.0) * cv * mean;
      return std::uniform_real_distribution<double>(mean - h, mean + h)(rng);
    }
    case Spread::kLognormal: {
      const double s2 = std::log1p(cv * cv);
      return std::lognormal_distribution<double>(std::log(mean) - 0.5 * s2, std::sqrt(s2))(rng);
    }
    case Spread::kWeibull: {
      const double k = weibull_shape(cv);
      return std::weibull_distribution<double>(k, mean / std::tgamma(1.0 + 1.0 / k))(rng);
    }
    case Spread::kNone:
      break;
  }
  return mean;
}

double weibull_cv(double k) {
  const double g1 = std::tgamma(1.0 + 1.0 / k), g2 = std::tgamma(1.0 + 2.0 / k);
  return std::sqrt(g2 / (g1 * g1) - 1.0);
}

}  // namespace

// cv falls monotonically with the shape: bisection on ln k over [0.3, 200] (cv 3.1 to 0.006).
double weibull_shape(double cv) {
  double lo = std::log(0.3), hi = std::log(200.0);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (weibull_cv(std::exp(mid)) > cv ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

GeometryDraw draw_bond_geometry(World& w, const GeometrySpread& spread) {
  GeometryDraw out;
  if (!spread.any()) return out;
  // Two streams from the one seed, so that spreading alpha does not change the betas drawn.
  std::mt19937_64 rng_alpha(spread.seed), rng_beta(spread.seed ^ 0x9e3779b97f4a7c15ull);
  Bonds& b = w.bonds;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const double rmin = std::min(w.p.r[b.i[k]], w.p.r[b.j[k]]);
    double alpha = draw(spread.alpha, w.material.alpha, spread.alpha_cv, rng_alpha);
    double beta = draw(spread.beta, w.material.beta, spread.beta_cv, rng_beta);
    const double a = std::clamp(alpha, 0.01, 1.0), c = std::clamp(beta, 0.0, 0.99 * a);
    out.alpha_clipped += a != alpha;
    out.beta_clipped += c != beta;
    b.b[k] = a * rmin;
    b.c[k] = b.c0[k] = c * rmin;
    update_bond_stiffness(w, k);
  }
  return out;
}

}  // namespace granlab::dem
