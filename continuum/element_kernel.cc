// The CST internal forces of continuum/element_kernel.h, scalar and on vectors. The vector
// kernel is compiled once per instruction set by Highway's foreach_target and chosen at run
// time. Every lane does the scalar kernel's operations in its order (the zero each strain
// sum starts from included), without fused multiply-adds (this file is compiled with
// -ffp-contract=off), so the forces are the scalar kernel's to the last bit. The lanes of a
// vector are elements of one colour, so their six dofs each are all distinct and the
// gather-subtract-scatter of f has no conflicts; every dof still receives one contribution
// per colour, colours in sequence, as in the scalar loop.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "continuum/element_kernel.cc"
#include <hwy/foreach_target.h>  // before highway.h
#include <hwy/highway.h>

#include "continuum/element_kernel.h"

HWY_BEFORE_NAMESPACE();
namespace granlab::continuum {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Elements [k, k + N) of one colour.
template <class D>
HWY_INLINE void ElementVector(D d, const ElementArrays& e, int k, const PlaneC& C, const double* u, double* f) {
  using V = hn::Vec<D>;
  const hn::RebindToSigned<D> di;
  const hn::Rebind<std::int32_t, D> d32;
  const auto i0 = hn::PromoteTo(di, hn::LoadU(d32, e.dof0.data() + k));
  const auto i1 = hn::PromoteTo(di, hn::LoadU(d32, e.dof1.data() + k));
  const auto i2 = hn::PromoteTo(di, hn::LoadU(d32, e.dof2.data() + k));
  const V ux0 = hn::GatherIndex(d, u, i0), uy0 = hn::GatherIndex(d, u + 1, i0);
  const V ux1 = hn::GatherIndex(d, u, i1), uy1 = hn::GatherIndex(d, u + 1, i1);
  const V ux2 = hn::GatherIndex(d, u, i2), uy2 = hn::GatherIndex(d, u + 1, i2);
  const V b0 = hn::LoadU(d, e.b0.data() + k), b1 = hn::LoadU(d, e.b1.data() + k), b2 = hn::LoadU(d, e.b2.data() + k);
  const V c0 = hn::LoadU(d, e.c0.data() + k), c1 = hn::LoadU(d, e.c1.data() + k), c2 = hn::LoadU(d, e.c2.data() + k);
  const V A = hn::LoadU(d, e.area.data() + k), zero = hn::Zero(d);
  const V exx = hn::Add(hn::Add(hn::Add(zero, hn::Mul(b0, ux0)), hn::Mul(b1, ux1)), hn::Mul(b2, ux2));
  const V eyy = hn::Add(hn::Add(hn::Add(zero, hn::Mul(c0, uy0)), hn::Mul(c1, uy1)), hn::Mul(c2, uy2));
  const V gxy = hn::Add(hn::Add(hn::Add(zero, hn::Add(hn::Mul(c0, ux0), hn::Mul(b0, uy0))),
                                hn::Add(hn::Mul(c1, ux1), hn::Mul(b1, uy1))),
                        hn::Add(hn::Mul(c2, ux2), hn::Mul(b2, uy2)));
  auto row = [&](double r0, double r1, double r2) {
    return hn::Mul(A, hn::Add(hn::Add(hn::Mul(hn::Set(d, r0), exx), hn::Mul(hn::Set(d, r1), eyy)),
                              hn::Mul(hn::Set(d, r2), gxy)));
  };
  const V sxx = row(C.c00, C.c01, C.c02), syy = row(C.c10, C.c11, C.c12), sxy = row(C.c20, C.c21, C.c22);
  auto sub = [&](const auto& idx, double* to, V v) { hn::ScatterIndex(hn::Sub(hn::GatherIndex(d, to, idx), v), d, to, idx); };
  sub(i0, f, hn::Add(hn::Mul(b0, sxx), hn::Mul(c0, sxy)));
  sub(i0, f + 1, hn::Add(hn::Mul(c0, syy), hn::Mul(b0, sxy)));
  sub(i1, f, hn::Add(hn::Mul(b1, sxx), hn::Mul(c1, sxy)));
  sub(i1, f + 1, hn::Add(hn::Mul(c1, syy), hn::Mul(b1, sxy)));
  sub(i2, f, hn::Add(hn::Mul(b2, sxx), hn::Mul(c2, sxy)));
  sub(i2, f + 1, hn::Add(hn::Mul(c2, syy), hn::Mul(b2, sxy)));
}

void ElementForcesVector(const ElementArrays& e, int begin, int end, const PlaneC& C, const double* u, double* f) {
  const hn::ScalableTag<double> d;
  const int n = static_cast<int>(hn::Lanes(d));
  int k = begin;
  for (; k + n <= end; k += n) ElementVector(d, e, k, C, u, f);
  element_forces_scalar(e, k, end, C, u, f);
}

const char* TargetHere() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace granlab::continuum
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace granlab::continuum {

HWY_EXPORT(ElementForcesVector);
HWY_EXPORT(TargetHere);

void element_forces_scalar(const ElementArrays& e, int begin, int end, const PlaneC& C, const double* u, double* f) {
  for (int k = begin; k < end; ++k) {
    const int d[3] = {e.dof0[k], e.dof1[k], e.dof2[k]};
    const double b[3] = {e.b0[k], e.b1[k], e.b2[k]}, c[3] = {e.c0[k], e.c1[k], e.c2[k]}, A = e.area[k];
    double exx = 0.0, eyy = 0.0, gxy = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double ux = u[d[i]], uy = u[d[i] + 1];
      exx += b[i] * ux;
      eyy += c[i] * uy;
      gxy += c[i] * ux + b[i] * uy;
    }
    const double sxx = A * (C.c00 * exx + C.c01 * eyy + C.c02 * gxy);
    const double syy = A * (C.c10 * exx + C.c11 * eyy + C.c12 * gxy);
    const double sxy = A * (C.c20 * exx + C.c21 * eyy + C.c22 * gxy);
    for (int i = 0; i < 3; ++i) {
      f[d[i]] -= b[i] * sxx + c[i] * sxy;
      f[d[i] + 1] -= c[i] * syy + b[i] * sxy;
    }
  }
}

void element_forces(const ElementArrays& e, int begin, int end, const PlaneC& C, const double* u, double* f) {
  HWY_DYNAMIC_DISPATCH(ElementForcesVector)(e, begin, end, C, u, f);
}

const char* element_kernel_target() { return HWY_DYNAMIC_DISPATCH(TargetHere)(); }

}  // namespace granlab::continuum
#endif
