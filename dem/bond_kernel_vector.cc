// The bond law of dem/bond_force_scalar.h on N bonds at once (docs/physics.md sections 3
// and 5.6), compiled once per instruction set by Highway's foreach_target and chosen at run
// time. Every lane does the scalar law's operations in the scalar law's order, without
// fused multiply-adds (this file is compiled with -ffp-contract=off), and square root and
// division are correctly rounded on every target: the records are the scalar law's to the
// last bit. A vector whose bonds include a broken one, or a turn outside the series' range,
// is handed to the scalar law whole. The records leave the vector with contiguous stores, a
// field at a time; no force is scattered here (dem/bond_kernel.cc adds them per particle).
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

// The bond indices k and particle indices i, j of slots [m, m + N) of a run as 64-bit
// lanes, and whether any of the bonds is broken. Listed reads k from run.bonds (staged
// through the stack); otherwise k = k0 + m.., and i, j are loaded as 32-bit vectors and
// widened.
template <bool Listed, class DI, class VI = hn::Vec<DI>>
bool BondIndices(DI di, const BondArrays& a, const RecordRun& run, std::size_t m, VI& vk, VI& vi, VI& vj) {
  const std::size_t n = hn::Lanes(di);
  if constexpr (Listed) {
    HWY_ALIGN std::int64_t kk[HWY_MAX_BYTES / 8], ii[HWY_MAX_BYTES / 8], jj[HWY_MAX_BYTES / 8];
    bool broken = false;
    for (std::size_t l = 0; l < n; ++l) {
      const std::size_t k = run.bonds[m + l];
      kk[l] = std::int64_t(k), ii[l] = a.bi[k], jj[l] = a.bj[k];
      broken |= a.broken[k] != 0;
    }
    vk = hn::Load(di, kk), vi = hn::Load(di, ii), vj = hn::Load(di, jj);
    return broken;
  } else {
    const hn::Rebind<std::int32_t, DI> d32;
    const std::size_t k = run.k0 + m;
    vk = hn::Zero(di);  // unused: the bond arrays are loaded contiguously
    vi = hn::PromoteTo(di, hn::LoadU(d32, a.bi + k)), vj = hn::PromoteTo(di, hn::LoadU(d32, a.bj + k));
    std::uint64_t flags = 0;  // at most 8 lanes of doubles: the broken flags fit one word
    std::memcpy(&flags, a.broken + k, n);
    return flags != 0;
  }
}

#if HWY_TARGET != HWY_SCALAR
// Four records of four doubles into four vectors of their fields (c0 the first fields, in
// record order): the 4 x 4 transpose on 256-bit vectors.
template <class D4, class V4 = hn::Vec<D4>>
HWY_INLINE void Transpose4(D4 d4, V4 r0, V4 r1, V4 r2, V4 r3, V4& c0, V4& c1, V4& c2, V4& c3) {
  const V4 t0 = hn::InterleaveLower(d4, r0, r1), t1 = hn::InterleaveUpper(d4, r0, r1);
  const V4 t2 = hn::InterleaveLower(d4, r2, r3), t3 = hn::InterleaveUpper(d4, r2, r3);
  c0 = hn::ConcatLowerLower(d4, t2, t0), c1 = hn::ConcatLowerLower(d4, t3, t1);
  c2 = hn::ConcatUpperUpper(d4, t2, t0), c3 = hn::ConcatUpperUpper(d4, t3, t1);
}
#endif

// The ends' (x, y, phi, r) of N bonds from a run's packed block, idx[l] the particle of lane
// l: with 4 or 8 lanes one 256-bit load per end and 4 x 4 transposes; with fewer lanes
// gathers from the packed records.
template <class D, class Index, class V = hn::Vec<D>>
HWY_INLINE void PackedEnds(D d, const RecordRun& run, const Index* idx, V& x, V& y, V& phi, V& r) {
  const double* P = run.packed;
  const std::int64_t base = std::int64_t(run.base);
#if HWY_TARGET != HWY_SCALAR
  auto at = [&](std::size_t l) { return P + 4 * (idx[l] - base); };
  if constexpr (hn::MaxLanes(D()) == 8) {
    // A_l = (record l | record l + 4); interleaving pairs within 128-bit blocks, then moving
    // whole blocks, gives each field in lane order with 12 shuffles instead of two 4 x 4
    // transposes and four combines (20).
    const hn::Half<D> d4;
    auto pair = [&](std::size_t l) { return hn::Combine(d, hn::LoadU(d4, at(l + 4)), hn::LoadU(d4, at(l))); };
    const V a0 = pair(0), a1 = pair(1), a2 = pair(2), a3 = pair(3);
    const V t0 = hn::InterleaveLower(d, a0, a1), t1 = hn::InterleaveUpper(d, a0, a1);  // x p | y r of 0, 1, 4, 5
    const V t2 = hn::InterleaveLower(d, a2, a3), t3 = hn::InterleaveUpper(d, a2, a3);  // the same of 2, 3, 6, 7
    x = hn::OddEvenBlocks(hn::SwapAdjacentBlocks(t2), t0), phi = hn::OddEvenBlocks(t2, hn::SwapAdjacentBlocks(t0));
    y = hn::OddEvenBlocks(hn::SwapAdjacentBlocks(t3), t1), r = hn::OddEvenBlocks(t3, hn::SwapAdjacentBlocks(t1));
  } else if constexpr (hn::MaxLanes(D()) == 4) {
    Transpose4(d, hn::LoadU(d, at(0)), hn::LoadU(d, at(1)), hn::LoadU(d, at(2)), hn::LoadU(d, at(3)), x, y, phi, r);
  } else
#endif
  {
    const hn::RebindToSigned<D> di;
    HWY_ALIGN std::int64_t wide[HWY_MAX_BYTES / 8];
    for (std::size_t l = 0; l < hn::Lanes(d); ++l) wide[l] = std::int64_t(idx[l]);
    const auto v = hn::Mul(hn::Sub(hn::Load(di, wide), hn::Set(di, base)), hn::Set(di, 4));
    x = hn::GatherIndex(d, P, v), y = hn::GatherIndex(d, P + 1, v);
    phi = hn::GatherIndex(d, P + 2, v), r = hn::GatherIndex(d, P + 3, v);
  }
}

// Slots [m, m + N) of a run: the bond law on N bonds, their two ends' records stored field
// by field (bond_records' layout). Listed bonds are gathered from the bond arrays, the others
// loaded contiguously; their ends come from the run's packed block, or (the seam) are
// gathered from the particle arrays.
template <bool Listed>
void RecordVector(const BondArrays& a, const RecordRun& run, std::size_t m) {
  const hn::ScalableTag<double> d;
  const hn::RebindToSigned<decltype(d)> di;
  using V = hn::Vec<decltype(d)>;
  const std::size_t n = hn::Lanes(d);
  hn::Vec<decltype(di)> vk, vi, vj;
  if (BondIndices<Listed>(di, a, run, m, vk, vi, vj)) return bond_records_range(a, run, m, m + n);
  const std::size_t k = run.k0 + m;
  auto bond = [&](const double* v) { return Listed ? hn::GatherIndex(d, v, vk) : hn::LoadU(d, v + k); };
  auto put = [&](V v, double* to) { Listed ? hn::ScatterIndex(v, d, to, vk) : hn::StoreU(v, d, to + k); };
  V xi, yi, phi_i, ri, xj, yj, phi_j, rj;
  if (run.packed) {
    // The ends' indices as scalars: the bond arrays' own (contiguous bonds) or staged ones.
    HWY_ALIGN std::int64_t ii[HWY_MAX_BYTES / 8], jj[HWY_MAX_BYTES / 8];
    if (Listed) {
      hn::Store(vi, di, ii), hn::Store(vj, di, jj);
      PackedEnds(d, run, ii, xi, yi, phi_i, ri);
      PackedEnds(d, run, jj, xj, yj, phi_j, rj);
    } else {
      PackedEnds(d, run, a.bi + k, xi, yi, phi_i, ri);
      PackedEnds(d, run, a.bj + k, xj, yj, phi_j, rj);
    }
  } else {
    xi = hn::GatherIndex(d, a.x, vi), yi = hn::GatherIndex(d, a.y, vi);
    xj = hn::GatherIndex(d, a.x, vj), yj = hn::GatherIndex(d, a.y, vj);
    phi_i = hn::GatherIndex(d, a.phi, vi), ri = hn::GatherIndex(d, a.r, vi);
    phi_j = hn::GatherIndex(d, a.phi, vj), rj = hn::GatherIndex(d, a.r, vj);
  }
  const V dx = hn::Sub(xj, xi), dy = hn::Sub(yj, yi);
  const V dist = hn::Sqrt(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)));
  const V inv_d = hn::Div(hn::Set(d, 1.0), dist);
  const V nx = hn::Mul(dx, inv_d), ny = hn::Mul(dy, inv_d);
  const V oux = bond(a.ux), ouy = bond(a.uy);
  const V s = hn::Sub(hn::Mul(oux, ny), hn::Mul(ouy, nx)), dot = hn::Add(hn::Mul(oux, nx), hn::Mul(ouy, ny));
  const auto small = hn::And(hn::Gt(dot, hn::Zero(d)), hn::Lt(hn::Abs(s), hn::Set(d, 0.05)));
  if (!hn::AllTrue(d, small)) return bond_records_range(a, run, m, m + n);
  const V theta = hn::Add(bond(a.th), AsinSeries(d, s));
  put(theta, a.th), put(nx, a.ux), put(ny, a.uy);
  const V rs = hn::Add(ri, rj);
  const V u_n = hn::Sub(dist, bond(a.d0));
  const V u_s = hn::Sub(hn::Mul(rs, hn::Sub(theta, bond(a.theta0))), hn::Add(hn::Mul(ri, phi_i), hn::Mul(rj, phi_j)));
  const V dpsi = hn::Sub(phi_j, phi_i);
  const V fn = hn::Mul(hn::Neg(bond(a.kn)), u_n);
  const V ts = hn::Mul(bond(a.ks), u_s), ft = hn::Mul(hn::Mul(hn::Neg(ts), rs), inv_d);
  const V Fx = hn::Sub(hn::Mul(fn, nx), hn::Mul(ft, ny)), Fy = hn::Add(hn::Mul(fn, ny), hn::Mul(ft, nx));
  const V tr = hn::Mul(bond(a.kr), dpsi);
  const std::size_t j = run.count + m;
  hn::StoreU(hn::Neg(Fx), d, run.X() + m), hn::StoreU(hn::Neg(Fy), d, run.Y() + m);
  hn::StoreU(hn::Add(hn::Mul(ts, ri), tr), d, run.T() + m);
  hn::StoreU(Fx, d, run.X() + j), hn::StoreU(Fy, d, run.Y() + j), hn::StoreU(hn::Sub(hn::Mul(ts, rj), tr), d, run.T() + j);
}

void BondRecordsVector(const BondArrays& a, const RecordRun& run, std::size_t lo, std::size_t hi) {
  const std::size_t n = hn::Lanes(hn::ScalableTag<double>());
  std::size_t m = lo;
  for (; m + n <= hi; m += n) run.bonds ? RecordVector<true>(a, run, m) : RecordVector<false>(a, run, m);
  bond_records_range(a, run, m, hi);
}

// Particles [lo, hi) as (x, y, phi, r) records at packed + 4 (p - lo).
void PackParticlesVector(const BondArrays& a, std::size_t lo, std::size_t hi, double* packed) {
  const hn::ScalableTag<double> d;
  const std::size_t n = hn::Lanes(d);
  std::size_t p = lo;
  for (; p + n <= hi; p += n)
    hn::StoreInterleaved4(hn::LoadU(d, a.x + p), hn::LoadU(d, a.y + p), hn::LoadU(d, a.phi + p), hn::LoadU(d, a.r + p), d,
                          packed + 4 * (p - lo));
  for (; p < hi; ++p) {
    double* q = packed + 4 * (p - lo);
    q[0] = a.x[p], q[1] = a.y[p], q[2] = a.phi[p], q[3] = a.r[p];
  }
}

const char* TargetHere() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace granlab::dem::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace granlab::dem::detail {

HWY_EXPORT(BondRecordsVector);
HWY_EXPORT(PackParticlesVector);
HWY_EXPORT(TargetHere);

void pack_particles_vector(const BondArrays& a, std::size_t lo, std::size_t hi, double* packed) {
  HWY_DYNAMIC_DISPATCH(PackParticlesVector)(a, lo, hi, packed);
}

void bond_records_vector(const BondArrays& a, const RecordRun& run, std::size_t lo, std::size_t hi) {
  HWY_DYNAMIC_DISPATCH(BondRecordsVector)(a, run, lo, hi);
}

const char* bond_vector_target() { return HWY_DYNAMIC_DISPATCH(TargetHere)(); }

}  // namespace granlab::dem::detail
#endif
