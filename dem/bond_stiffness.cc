#include "dem/bond_stiffness.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace granlab::dem {

double strip_length(const BondGeometry& g, double y) {
  return g.d0 - std::sqrt(g.Ri * g.Ri - y * y) - std::sqrt(g.Rj * g.Rj - y * y);
}

double paper_phi(double a, double theta) {
  const double s = std::sqrt(a * a - 1.0);
  const double ct = std::cos(theta);
  return -theta + a / s * std::acos((a * ct - 1.0) / (a - ct));
}

double paper_psi(double a, double theta) {
  const double s = std::sqrt(a * a - 1.0);
  const double ct = std::cos(theta);
  return theta / 2.0 + std::sin(2.0 * theta) / 4.0 + a * std::sin(theta) + (a * a - 1.0) * theta -
         a * s * std::acos((a * ct - 1.0) / (a - ct));
}

namespace {

void check_geometry(const BondGeometry& g) {
  const double rmin = std::min(g.Ri, g.Rj);
  if (!(g.Ri > 0 && g.Rj > 0) || !(g.b > 0) || g.b > rmin || !(g.c >= 0) || !(g.c < g.b))
    throw std::invalid_argument("bond geometry: need radii > 0, 0 <= c < b <= min radius");
  // The shortest strip is the innermost one at |y| = c; it must have positive length.
  if (!(strip_length(g, g.c) > 0))
    throw std::invalid_argument("bond geometry: the disks overlap inside the bond (L(c) <= 0)");
}

}  // namespace

// Equal radii: y = R sin(theta), L = 2R (a - cos theta), dy = R cos theta dtheta, both
// sides of the crack counted, which gives [Phi] and R^2 [Psi] (see the header).
StripIntegrals strip_integrals_closed_form(const BondGeometry& g) {
  check_geometry(g);
  if (g.Ri != g.Rj) throw std::invalid_argument("closed-form strip integrals need equal radii");
  const double R = g.Ri;
  const double a = g.d0 / (2.0 * R);
  if (!(a > 1.0)) throw std::invalid_argument("closed-form strip integrals need a gap (a > 1)");
  const double tb = std::asin(g.b / R), tc = std::asin(g.c / R);
  return {paper_phi(a, tb) - paper_phi(a, tc), R * R * (paper_psi(a, tb) - paper_psi(a, tc))};
}

namespace {

struct Integrand {
  const BondGeometry* g;
  int power;  // 0: 1/L, 2: y^2/L
};

double integrand(double y, void* p) {
  const auto* in = static_cast<const Integrand*>(p);
  const double L = strip_length(*in->g, y);
  return (in->power == 0 ? 1.0 : y * y) / L;
}

double integrate(const BondGeometry& g, int power) {
  constexpr std::size_t kLimit = 1000;
  std::unique_ptr<gsl_integration_workspace, decltype(&gsl_integration_workspace_free)> ws(
      gsl_integration_workspace_alloc(kLimit), gsl_integration_workspace_free);
  Integrand in{&g, power};
  gsl_function f{&integrand, &in};
  double result = 0, abserr = 0;
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  // Near-touching pairs give a sharp peak at y = c: QAGS (with extrapolation) handles it.
  const int status = gsl_integration_qags(&f, g.c, g.b, 0.0, 1e-13, kLimit, ws.get(), &result, &abserr);
  gsl_set_error_handler(old);
  if (status != GSL_SUCCESS && status != GSL_EROUND)
    throw std::runtime_error(std::string("strip quadrature failed: ") + gsl_strerror(status));
  return 2.0 * result;  // both sides of the crack
}

}  // namespace

StripIntegrals strip_integrals_quadrature(const BondGeometry& g) {
  check_geometry(g);
  return {integrate(g, 0), integrate(g, 2)};
}

StripIntegrals strip_integrals(const BondGeometry& g) {
  if (g.Ri == g.Rj && g.d0 > 2.0 * g.Ri) return strip_integrals_closed_form(g);
  return strip_integrals_quadrature(g);
}

BondStiffness bond_stiffness(const BondGeometry& g, double E_b, double nu_b) {
  const StripIntegrals s = strip_integrals(g);
  const double G_b = E_b / (2.0 * (1.0 + nu_b));
  return {E_b * s.inv_length, G_b * s.inv_length, E_b * s.y2_inv_length};
}

}  // namespace granlab::dem
