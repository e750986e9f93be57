// The sparse Cholesky factor behind the static path (docs/physics.md section 6.2.1).
//
// K over the free dofs is factorised with CHOLMOD's supernodal LL^T. The fill-reducing
// ordering and the supernodes depend on the pattern of K alone, so they are computed once per
// geometry (StaticAnalysis) on the pattern with every bond present, broken or not; a broken
// bond is then a structural zero, and one analysis serves every crack of the geometry.
//
// A crack event changes one bond's K_n, K_s, K_r, so K changes by
//     dK = dK_n g_n g_n^T + dK_s g_s g_s^T + dK_r g_r g_r^T,
// a term of rank at most 3 (negative: growth and breaks only soften). The factor follows it
// by CHOLMOD's update/downdate (Davis & Hager) instead of a new factorisation; the factor is
// then simplicial LDL^T. The changes of one round of events are applied together before the
// next solve, and a round that changes many bonds at once (an intact sample, where every
// bond of a row meets the criterion at the same load) is cheaper as a new factorisation: past
// fl / lnz rank-1 terms (fl the factorisation's flops, lnz the factor's entries) it is one. A particle whose last bond breaks would leave a zero block in K; its
// dofs get a unit-scale diagonal instead (with a zero right-hand side they stay at u = 0),
// as the first factorisation gives to particles that start with no intact bond.
//
// A sweep over cracks factorises the intact sample once (the reference) and starts each crack
// from a copy of that factor, downdated by its severed bonds. The copy goes into the memory of
// a StaticWorkspace that the cracks evaluated one after the other on a thread share: the
// factor is larger than glibc's largest mmap threshold (32 MB), so a copy into fresh memory
// maps fresh pages, and faulting them in cost more system time than the sweep's arithmetic
// took (docs/speed.md section 5).
//
// The assembled K is kept alongside and every solve checks its residual: above
// kRefactorResidual the factor is rebuilt from K (never met in the tests; a guard against
// round-off accumulating over very long event sequences).
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "dem/state.h"

namespace granlab::dem {

struct StaticLoading {
  std::vector<std::int32_t> fixed;   // held at u = 0, no rotation
  std::vector<std::int32_t> driven;  // displaced by (ux, uy) per unit load, no rotation
  double ux_m = 0, uy_m = 1;
};

// Singular when the smallest pivot of LDL^T is below this fraction of the largest (a loose
// cluster gives a pivot at round-off).
inline constexpr double kSingularPivot = 1e-12;
inline constexpr double kRefactorResidual = 1e-10;

// The ordering and supernodes of K for one geometry and loading, and optionally the factor of
// a reference state of its bonds. Read-only once built, so factors on several threads may
// share it.
class StaticAnalysis {
 public:
  StaticAnalysis(const Particles& p, const Bonds& b, const StaticLoading& load);
  // Factorises K in the state b (for a sweep, the intact sample). A factor of a state that
  // only breaks or softens bonds of this one then starts from a copy of it, downdated by the
  // differences, instead of from a new factorisation.
  void factorise_reference(const Particles& p, const Bonds& b);
  ~StaticAnalysis();
  StaticAnalysis(const StaticAnalysis&) = delete;
  StaticAnalysis& operator=(const StaticAnalysis&) = delete;
  // Same particle count, bond list and loading as the ones analysed (checked by the factor).
  bool fits(const Particles& p, const Bonds& b, const StaticLoading& load) const;
  std::size_t free_dofs() const;
  double factor_flops() const;    // CHOLMOD's flop count of one factorisation
  double factor_entries() const;  // entries of L

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// The memory a StaticFactor works in (its factor, K, CHOLMOD's workspace, the solve's
// vectors), kept from one factor to the next: the next factor started from a reference copies
// it into these arrays when their kind and size fit. One factor at a time uses it.
class StaticWorkspace {
 public:
  StaticWorkspace();
  ~StaticWorkspace();
  StaticWorkspace(const StaticWorkspace&) = delete;
  StaticWorkspace& operator=(const StaticWorkspace&) = delete;
  // Factors allocated for a start from the reference (the rest restored one in place).
  std::size_t factor_allocations() const;
  // The working factor's numeric array, null before the first factor.
  const void* factor_values() const;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// The numeric factor of the current K, and the linear solution for a unit load.
class StaticFactor {
 public:
  // Throws std::invalid_argument when the analysis is of another geometry or loading. With
  // `ws`, the factor works in its memory (and leaves its state there when destroyed).
  StaticFactor(const StaticAnalysis& a, const Particles& p, const Bonds& b, const StaticLoading& load,
               StaticWorkspace* ws = nullptr);
  ~StaticFactor();
  StaticFactor(const StaticFactor&) = delete;
  StaticFactor& operator=(const StaticFactor&) = delete;

  // False when K is singular (a loose cluster). Brings the factor up to date with the changes.
  bool ok();
  // Bond k's stiffnesses were (kn0, ks0, kr0), intact; b holds its new ones (or its break).
  void change_bond(const Particles& p, const Bonds& b, std::size_t k, double kn0, double ks0, double kr0);
  // u over all dofs (the prescribed values on the Dirichlet dofs) for the current K.
  Eigen::VectorXd solve(const Particles& p, const Bonds& b);

  std::size_t updates() const;          // rank-1 updates and downdates applied
  std::size_t factorisations() const;   // numeric factorisations (0 when it started from the reference)
  double last_residual() const;         // |K u - f| / |f| of the last solve

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace granlab::dem
