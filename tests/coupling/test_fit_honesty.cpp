// Honest error bars on real data: independent short simulations (alpha = 0.9, phi0 = 0.4, the
// paper's Fig. 2 system) fitted for kappa and mu must scatter as their reported jackknife errors
// say: the spread's chi^2 with (seeds - 1) dof lies within its 99.9 % bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "coupling/compare/transport_fit.hpp"
#include "coupling/runs/simulation_run.hpp"

using namespace granflux;

namespace {
RunData short_run(unsigned long seed) {
  Scene s = parse_scene(R"(
[system]
N = 256
Lx = 20.0
Ly = 25.0
alpha = 0.9
[measure]
observers = ["n", "T", "q_kin", "q_int", "zeta"]
)",
                        "honesty");
  s.simulation.seed = seed;
  return measure_in_memory(s, 2000, 20, 256);  // warm-up longer than the relaxation seen here
}
// chi^2 with d dof, 99.9 % two-sided bounds (Wilson-Hilferty).
void bounds(int d, double& lo, double& hi) {
  const double s = std::sqrt(2.0 / (9.0 * d)), z = 3.29, m = 1 - 2.0 / (9.0 * d);
  lo = d * std::pow(m - z * s, 3), hi = d * std::pow(m + z * s, 3);
}
}  // namespace

TEST(FitHonesty, SeedsScatterAsTheJackknifeErrorsSay) {
  const int seeds = 10;
  std::vector<double> k, ke, m, me;
  for (int s = 1; s <= seeds; ++s) {
    const RunData r = short_run(s);
    const TransportFit f = fit_transport(r, "whole", 16);
    std::printf("seed %d: kappa %.5f ± %.5f (normal eq. %.5f), mu %.6f ± %.6f\n", s, f.kappa,
                f.kappa_jk_err, f.kappa_err, f.mu, f.mu_jk_err);
    k.push_back(f.kappa), ke.push_back(f.kappa_jk_err), m.push_back(f.mu),
        me.push_back(f.mu_jk_err);
  }
  auto chi2 = [&](const std::vector<double>& v, const std::vector<double>& e) {
    double wsum = 0, mean = 0, c = 0;
    for (size_t i = 0; i < v.size(); ++i) wsum += 1 / (e[i] * e[i]), mean += v[i] / (e[i] * e[i]);
    mean /= wsum;
    for (size_t i = 0; i < v.size(); ++i) c += std::pow((v[i] - mean) / e[i], 2);
    return c;
  };
  double lo, hi;
  bounds(seeds - 1, lo, hi);
  const double ck = chi2(k, ke), cm = chi2(m, me);
  std::printf("chi2 of the spread: kappa %.2f, mu %.2f (%d dof, 99.9 %% bounds %.2f to %.2f)\n", ck,
              cm, seeds - 1, lo, hi);
  EXPECT_GT(ck, lo);
  EXPECT_LT(ck, hi);
  EXPECT_GT(cm, lo);
  EXPECT_LT(cm, hi);
}
