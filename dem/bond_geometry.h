// Each bond's own geometry drawn from a distribution (docs/physics.md section 2.3): the bond
// half-width over the smaller radius, alpha, and the initial crack half-width over it, beta,
// "since each bond may have a different thickness". The scene gives each a mean (bond.alpha,
// bond.beta), and optionally a distribution with a coefficient of variation cv:
//
//   uniform     on mean (1 +- sqrt(3) cv)                      (its cv is cv)
//   lognormal   exp(N(mu, s^2)), s^2 = ln(1 + cv^2), mu = ln(mean) - s^2 / 2
//   weibull     shape k from cv^2 = Gamma(1 + 2/k) / Gamma(1 + 1/k)^2 - 1, scale mean / Gamma(1 + 1/k)
//
// drawn per bond in bond order (before the memory reordering, so a bond's draw does not depend
// on it) from the scene's own seed (bond.geometry_seed), then clipped to the physical range:
// alpha in [0.01, 1], beta in [0, 0.99 alpha] of the same bond (a crack as wide as its bond is
// a broken bond). The stiffnesses follow each bond's own values (dem/bond_stiffness.h).
#pragma once
#include <cstddef>
#include <cstdint>

#include "dem/world.h"

namespace granlab::dem {

enum class Spread { kNone, kUniform, kLognormal, kWeibull };
inline constexpr const char* kSpreadNames[] = {"none", "uniform", "lognormal", "weibull"};

struct GeometrySpread {
  Spread alpha = Spread::kNone, beta = Spread::kNone;
  double alpha_cv = 0, beta_cv = 0;
  std::uint64_t seed = 1;
  bool any() const { return (alpha != Spread::kNone && alpha_cv > 0) || (beta != Spread::kNone && beta_cv > 0); }
};

// The Weibull shape whose coefficient of variation is cv (0 < cv <= 3), by bisection.
double weibull_shape(double cv);

struct GeometryDraw {
  std::size_t alpha_clipped = 0, beta_clipped = 0;  // bonds whose draw was clipped
};

// Redraws every bond's b and c (and c0) from the material's means and `spread`, and its
// stiffnesses with them. Nothing changes when spread.any() is false.
GeometryDraw draw_bond_geometry(World& w, const GeometrySpread& spread);

}  // namespace granlab::dem
