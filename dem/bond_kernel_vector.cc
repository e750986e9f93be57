// The bond law of dem/bond_force_scalar.h on N bonds at once (docs/physics.md sections 3
// and 5.6), compiled once per instruction set by Highway's foreach_target and chosen at run
// time. Every lane does the scalar law's operations in the scalar law's order, without
// fused multiply-adds (this file is compiled with -ffp-contract=off), and square root and
// division are correctly rounded on every target: the forces are the scalar loop's to the
// last bit. A vector whose bonds include a broken one, or a turn outside the series' range,
// is handed to the scalar law whole.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "dem/bond_kernel_vector.cc"
#include <hwy/foreach_target.h>  // before highway.h
#include <hwy/highway.h>

#include <cstring>

#include "dem/bond_kernel_vector.h"

HWY_BEFORE_NAMESPACE();
namespace granlab::dem::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// asin(s) by the series of small_turn's range, Horner's scheme in the scalar order.
template <class D, class V>
V AsinSeries(D d, V s) {
  const V s2 = hn::Mul(s, s);
  V p = hn::Add(hn::Set(d, 35.0 / 1152), hn::Mul(s2, hn::Set(d, 63.0 / 2816)));
  p = hn::Add(hn::Set(d, 5.0 / 112), hn::Mul(s2, p));
  p = hn::Add(hn::Set(d, 3.0 / 40), hn::Mul(s2, p));
  p = hn::Add(hn::Set(d, 1.0 / 6), hn::Mul(s2, p));
  p = hn::Add(hn::Set(d, 1.0), hn::Mul(s2, p));
  return hn::Mul(s, p);
}

// The bond indices k and particle indices i, j of bonds [q, q + N) as 64-bit lanes, and
// whether any of them is broken. Ordered reads k from order (staged through the stack);
// otherwise k = q.. q + N, and i, j are loaded as 32-bit vectors and widened.
template <bool Ordered, class DI, class VI = hn::Vec<DI>>
bool BondIndices(DI di, const BondArrays& a, const std::uint32_t* order, std::ptrdiff_t q, VI& vk, VI& vi, VI& vj) {
  const std::size_t n = hn::Lanes(di);
  if constexpr (Ordered) {
    HWY_ALIGN std::int64_t kk[HWY_MAX_BYTES / 8], ii[HWY_MAX_BYTES / 8], jj[HWY_MAX_BYTES / 8];
    bool broken = false;
    for (std::size_t l = 0; l < n; ++l) {
      const std::size_t k = order[q + std::ptrdiff_t(l)];
      kk[l] = std::int64_t(k), ii[l] = a.bi[k], jj[l] = a.bj[k];
      broken |= a.broken[k] != 0;
    }
    vk = hn::Load(di, kk), vi = hn::Load(di, ii), vj = hn::Load(di, jj);
    return broken;
  } else {
    const hn::Rebind<std::int32_t, DI> d32;
    vk = hn::Zero(di);  // unused: the bond arrays are loaded contiguously
    vi = hn::PromoteTo(di, hn::LoadU(d32, a.bi + q)), vj = hn::PromoteTo(di, hn::LoadU(d32, a.bj + q));
    std::uint64_t flags = 0;  // at most 8 lanes of doubles: the broken flags fit one word
    std::memcpy(&flags, a.broken + q, n);
    return flags != 0;
  }
}

// Bonds [q, q + N) of the range; Ordered reads their indices from order (gathers from the
// bond arrays), otherwise they are the bonds q.. q + N themselves (contiguous loads).
template <bool Ordered>
void BondVector(const BondArrays& a, const std::uint32_t* order, std::ptrdiff_t q) {
  const hn::ScalableTag<double> d;
  const hn::RebindToSigned<decltype(d)> di;
  using V = hn::Vec<decltype(d)>;
  const std::size_t n = hn::Lanes(d);
  hn::Vec<decltype(di)> vk, vi, vj;
  if (BondIndices<Ordered>(di, a, order, q, vk, vi, vj)) return bond_force_range(a, order, q, q + std::ptrdiff_t(n));
  auto bond = [&](const double* v) { return Ordered ? hn::GatherIndex(d, v, vk) : hn::LoadU(d, v + q); };
  auto put = [&](V v, double* to) { Ordered ? hn::ScatterIndex(v, d, to, vk) : hn::StoreU(v, d, to + q); };
  const V dx = hn::Sub(hn::GatherIndex(d, a.x, vj), hn::GatherIndex(d, a.x, vi));
  const V dy = hn::Sub(hn::GatherIndex(d, a.y, vj), hn::GatherIndex(d, a.y, vi));
  const V dist = hn::Sqrt(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)));
  const V inv_d = hn::Div(hn::Set(d, 1.0), dist);
  const V nx = hn::Mul(dx, inv_d), ny = hn::Mul(dy, inv_d);
  const V oux = bond(a.ux), ouy = bond(a.uy);
  const V s = hn::Sub(hn::Mul(oux, ny), hn::Mul(ouy, nx)), dot = hn::Add(hn::Mul(oux, nx), hn::Mul(ouy, ny));
  const auto small = hn::And(hn::Gt(dot, hn::Zero(d)), hn::Lt(hn::Abs(s), hn::Set(d, 0.05)));
  if (!hn::AllTrue(d, small)) return bond_force_range(a, order, q, q + std::ptrdiff_t(n));
  const V theta = hn::Add(bond(a.th), AsinSeries(d, s));
  put(theta, a.th), put(nx, a.ux), put(ny, a.uy);
  const V ri = hn::GatherIndex(d, a.r, vi), rj = hn::GatherIndex(d, a.r, vj), rs = hn::Add(ri, rj);
  const V phi_i = hn::GatherIndex(d, a.phi, vi), phi_j = hn::GatherIndex(d, a.phi, vj);
  const V u_n = hn::Sub(dist, bond(a.d0));
  const V u_s = hn::Sub(hn::Mul(rs, hn::Sub(theta, bond(a.theta0))), hn::Add(hn::Mul(ri, phi_i), hn::Mul(rj, phi_j)));
  const V dpsi = hn::Sub(phi_j, phi_i);
  const V fn = hn::Mul(hn::Neg(bond(a.kn)), u_n);
  const V ts = hn::Mul(bond(a.ks), u_s), ft = hn::Mul(hn::Mul(hn::Neg(ts), rs), inv_d);
  const V Fx = hn::Sub(hn::Mul(fn, nx), hn::Mul(ft, ny)), Fy = hn::Add(hn::Mul(fn, ny), hn::Mul(ft, nx));
  const V tr = hn::Mul(bond(a.kr), dpsi);
  // The forces leave the vector through the stack and are added lane by lane, in bond order
  // as the scalar loop adds them: on x86 six gathers and six scatters of the force arrays
  // cost more than these twelve scalar accesses.
  HWY_ALIGN double fx[HWY_MAX_BYTES / 8], fy[HWY_MAX_BYTES / 8], ti[HWY_MAX_BYTES / 8], tj[HWY_MAX_BYTES / 8];
  HWY_ALIGN std::int64_t ii[HWY_MAX_BYTES / 8], jj[HWY_MAX_BYTES / 8];
  hn::Store(Fx, d, fx), hn::Store(Fy, d, fy);
  hn::Store(hn::Add(hn::Mul(ts, ri), tr), d, ti), hn::Store(hn::Sub(hn::Mul(ts, rj), tr), d, tj);
  hn::Store(vi, di, ii), hn::Store(vj, di, jj);
  for (std::size_t l = 0; l < n; ++l) {
    const std::int64_t i = ii[l], j = jj[l];
    a.fx[j] += fx[l];
    a.fy[j] += fy[l];
    a.fx[i] -= fx[l];
    a.fy[i] -= fy[l];
    a.tq[i] += ti[l];
    a.tq[j] += tj[l];
  }
}

void BondForceRangeVector(const BondArrays& a, const std::uint32_t* order, std::ptrdiff_t lo, std::ptrdiff_t hi) {
  const std::ptrdiff_t n = std::ptrdiff_t(hn::Lanes(hn::ScalableTag<double>()));
  std::ptrdiff_t q = lo;
  for (; q + n <= hi; q += n) order ? BondVector<true>(a, order, q) : BondVector<false>(a, order, q);
  bond_force_range(a, order, q, hi);
}

const char* TargetHere() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace granlab::dem::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace granlab::dem::detail {

HWY_EXPORT(BondForceRangeVector);
HWY_EXPORT(TargetHere);

void bond_force_range_vector(const BondArrays& a, const std::uint32_t* order, std::ptrdiff_t lo, std::ptrdiff_t hi) {
  HWY_DYNAMIC_DISPATCH(BondForceRangeVector)(a, order, lo, hi);
}

const char* bond_vector_target() { return HWY_DYNAMIC_DISPATCH(TargetHere)(); }

}  // namespace granlab::dem::detail
#endif
