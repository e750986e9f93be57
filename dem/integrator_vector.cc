// The Verlet passes of dem/integrator_vector.h, compiled once per instruction set by
// Highway's foreach_target (docs/physics.md section 5.5). The scalar loops they replace
// compute vx += 0.5 dt fx inv_m as ((0.5 dt) fx) inv_m and x += dt vx; the lanes do the same
// multiplications and additions, unfused (this file is compiled with -ffp-contract=off).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "dem/integrator_vector.cc"
#include <hwy/foreach_target.h>  // before highway.h
#include <hwy/highway.h>

#include "dem/integrator_vector.h"

HWY_BEFORE_NAMESPACE();
namespace granlab::dem::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <bool Drift, int Kicks = 1>
void Pass(const VerletArrays& a, double dt, std::size_t lo, std::size_t hi) {
  const hn::ScalableTag<double> d;
  const std::size_t n = hn::Lanes(d);
  const double h = 0.5 * dt;
  const auto vh = hn::Set(d, h), vdt = hn::Set(d, dt), zero = hn::Zero(d);
  std::size_t k = lo;
  for (; k + n <= hi; k += n) {
    const auto im = hn::LoadU(d, a.inv_m + k), iI = hn::LoadU(d, a.inv_I + k);
    const auto ax = hn::Mul(hn::Mul(vh, hn::LoadU(d, a.fx + k)), im);
    const auto ay = hn::Mul(hn::Mul(vh, hn::LoadU(d, a.fy + k)), im);
    const auto aw = hn::Mul(hn::Mul(vh, hn::LoadU(d, a.t + k)), iI);
    auto vx = hn::Add(hn::LoadU(d, a.vx + k), ax), vy = hn::Add(hn::LoadU(d, a.vy + k), ay);
    auto w = hn::Add(hn::LoadU(d, a.w + k), aw);
    if constexpr (Kicks == 2) vx = hn::Add(vx, ax), vy = hn::Add(vy, ay), w = hn::Add(w, aw);
    hn::StoreU(vx, d, a.vx + k), hn::StoreU(vy, d, a.vy + k), hn::StoreU(w, d, a.w + k);
    if constexpr (Drift) {
      hn::StoreU(zero, d, a.fx + k), hn::StoreU(zero, d, a.fy + k), hn::StoreU(zero, d, a.t + k);
      hn::StoreU(hn::Add(hn::LoadU(d, a.x + k), hn::Mul(vdt, vx)), d, a.x + k);
      hn::StoreU(hn::Add(hn::LoadU(d, a.y + k), hn::Mul(vdt, vy)), d, a.y + k);
      hn::StoreU(hn::Add(hn::LoadU(d, a.phi + k), hn::Mul(vdt, w)), d, a.phi + k);
    }
  }
  for (; k < hi; ++k) {
    for (int kick = 0; kick < Kicks; ++kick) {
      a.vx[k] += h * a.fx[k] * a.inv_m[k];
      a.vy[k] += h * a.fy[k] * a.inv_m[k];
      a.w[k] += h * a.t[k] * a.inv_I[k];
    }
    if constexpr (Drift) {
      a.fx[k] = a.fy[k] = a.t[k] = 0.0;
      a.x[k] += dt * a.vx[k];
      a.y[k] += dt * a.vy[k];
      a.phi[k] += dt * a.w[k];
    }
  }
}

void KickDriftClear(const VerletArrays& a, double dt, std::size_t lo, std::size_t hi) { Pass<true>(a, dt, lo, hi); }
void KickKickDriftClear(const VerletArrays& a, double dt, std::size_t lo, std::size_t hi) {
  Pass<true, 2>(a, dt, lo, hi);
}
void Kick(const VerletArrays& a, double dt, std::size_t lo, std::size_t hi) { Pass<false>(a, dt, lo, hi); }

}  // namespace HWY_NAMESPACE
}  // namespace granlab::dem::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace granlab::dem::detail {

HWY_EXPORT(KickDriftClear);
HWY_EXPORT(KickKickDriftClear);
HWY_EXPORT(Kick);

void kick_drift_clear_vector(const VerletArrays& a, double dt, std::size_t lo, std::size_t hi) {
  HWY_DYNAMIC_DISPATCH(KickDriftClear)(a, dt, lo, hi);
}
void kick_kick_drift_clear_vector(const VerletArrays& a, double dt, std::size_t lo, std::size_t hi) {
  HWY_DYNAMIC_DISPATCH(KickKickDriftClear)(a, dt, lo, hi);
}
void kick_vector(const VerletArrays& a, double dt, std::size_t lo, std::size_t hi) {
  HWY_DYNAMIC_DISPATCH(Kick)(a, dt, lo, hi);
}

}  // namespace granlab::dem::detail
#endif
