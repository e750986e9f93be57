#include "bench/static_path.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "dem/labs/griffith.h"
#include "dem/linear_stiffness.h"
#include "dem/static/static_factor.h"

namespace granlab::bench {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double peak_rss_MB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

// Minor page faults and system time of the process so far: fresh pages for every crack's copy
// of the reference factor showed as both (dem/static/static_factor.h).
struct Faults {
  double minor = 0, system_s = 0;
  static Faults now() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return {double(u.ru_minflt), double(u.ru_stime.tv_sec) + 1e-6 * double(u.ru_stime.tv_usec)};
  }
};

// The previous static solve: K over the free dofs of bonded disks, Eigen's simplicial LDL^T.
// Returns u over all dofs (prescribed values included) and the factorisation's wall time.
Eigen::VectorXd eigen_solve(const dem::World& w, const dem::StaticLoading& load, double& factor_s) {
  const int n = int(w.p.size()), ndof = 3 * n;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(ndof);
  std::vector<char> held(std::size_t(ndof), 0), bonded(std::size_t(n), 0);
  for (int k : load.fixed) held[3 * k] = held[3 * k + 1] = held[3 * k + 2] = 1;
  for (int k : load.driven) {
    held[3 * k] = held[3 * k + 1] = held[3 * k + 2] = 1;
    u[3 * k] = load.ux_m;
    u[3 * k + 1] = load.uy_m;
  }
  for (std::size_t k = 0; k < w.bonds.size(); ++k)
    if (!w.bonds.broken[k]) bonded[w.bonds.i[k]] = bonded[w.bonds.j[k]] = 1;
  std::vector<int> index(std::size_t(ndof), -1);
  int nfree = 0;
  for (int d = 0; d < ndof; ++d)
    if (!held[d] && bonded[d / 3]) index[d] = nfree++;
  using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, std::ptrdiff_t>;
  std::vector<Eigen::Triplet<double, std::ptrdiff_t>> trip;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nfree);
  dem::for_each_stiffness_entry(w.p, w.bonds, [&](int da, int dc, double v) {
    if (index[da] < 0 || v == 0.0) return;
    if (index[dc] >= 0) trip.emplace_back(index[da], index[dc], v);
    else rhs[index[da]] -= v * u[dc];
  });
  SpMat K(nfree, nfree);
  K.setFromTriplets(trip.begin(), trip.end());
  const auto t0 = std::chrono::steady_clock::now();
  Eigen::SimplicialLDLT<SpMat> ldlt(K);
  factor_s = seconds_since(t0);
  const Eigen::VectorXd uf = ldlt.solve(rhs);
  for (int d = 0; d < ndof; ++d)
    if (index[d] >= 0) u[d] = uf[index[d]];
  return u;
}

nlohmann::json one_scale(int k, bool with_eigen) {
  const dem::GriffithSpec s = dem::large_spec(k);
  nlohmann::json j{{"large_scale", k}, {"rows", s.rows}, {"columns", s.columns}};
  auto t0 = std::chrono::steady_clock::now();
  dem::World w = dem::build_tensile_sample(s);
  j["particles"] = w.p.size();
  j["build_s"] = seconds_since(t0);
  const dem::StaticLoading load = dem::tensile_loading(w);
  t0 = std::chrono::steady_clock::now();
  dem::StaticAnalysis a(w.p, w.bonds, load);
  j["analysis_s"] = seconds_since(t0);
  j["free_dofs"] = a.free_dofs();
  j["factor_flops"] = a.factor_flops();
  j["factor_entries"] = a.factor_entries();
  t0 = std::chrono::steady_clock::now();
  a.factorise_reference(w.p, w.bonds);
  j["reference_factorisation_s"] = seconds_since(t0);
  dem::sever(w, dem::crack_bonds(w, s, dem::CrackSet::Flat, 25));
  t0 = std::chrono::steady_clock::now();
  dem::StaticFactor f(a, w.p, w.bonds, load);
  f.ok();
  const Eigen::VectorXd u = f.solve(w.p, w.bonds);
  j["crack_25_from_reference_s"] = seconds_since(t0);
  if (with_eigen) {
    double factor_s = 0;
    t0 = std::chrono::steady_clock::now();
    const Eigen::VectorXd u0 = eigen_solve(w, load, factor_s);
    j["eigen_simplicial_solve_s"] = seconds_since(t0);
    j["eigen_simplicial_factorisation_s"] = factor_s;
    j["solution_difference_relative"] = (u - u0).cwiseAbs().maxCoeff() / u0.cwiseAbs().maxCoeff();
    j["ratio_eigen_to_reference_start"] = j["eigen_simplicial_solve_s"].get<double>() /
                                          j["crack_25_from_reference_s"].get<double>();
  }
  std::vector<dem::StrengthCase> cases{{dem::CrackSet::Flat, 0}};
  for (int n = 1; n <= 25; ++n) cases.push_back({dem::CrackSet::Flat, n});
  t0 = std::chrono::steady_clock::now();
  const Faults f0 = Faults::now();
  dem::static_strengths(s, cases, dem::CrackLaw{});
  j["flat_sweep_1_25_s"] = seconds_since(t0);
  const Faults f1 = Faults::now();
  j["flat_sweep_minor_faults"] = f1.minor - f0.minor;
  j["flat_sweep_system_s"] = f1.system_s - f0.system_s;
  j["peak_rss_MB_so_far"] = peak_rss_MB();
  std::fprintf(stderr, "  large scale %d: %zu particles, flat sweep N = 0..25 in %.2f s\n", k, w.p.size(),
               j["flat_sweep_1_25_s"].get<double>());
  return j;
}

}  // namespace

nlohmann::json static_path_bench(const std::vector<int>& scales, int eigen_up_to) {
  nlohmann::json out = nlohmann::json::array();
  for (int k : scales) out.push_back(one_scale(k, k <= eigen_up_to));
  return out;
}

}  // namespace granlab::bench
