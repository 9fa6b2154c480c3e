// Closure verdicts on synthetic runs of known truth: the calibrated chi^2 of compare on replicas
// drawn from a closure's own solution with a known covariance: chi^2 follows chi2_dof (mean,
// Kolmogorov-Smirnov), and a closure whose kappa is off by the reported resolution is rejected at p
// = 0.01 in half of the replicas.
#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/scene_edit.hpp"
#include "coupling/compare/chi2_test.hpp"
#include "coupling/compare/compare.hpp"
#include "tests/coupling/synthetic_runs.hpp"

using namespace granflux;

namespace {
Scene scene(double alpha, const std::string& extra = "") {
  return synthetic_runs::fig2_scene(alpha, extra);
}

// A fixed correlation of M components: half of it shared through M/4 common modes, half
// independent.
Eigen::MatrixXd correlation(Eigen::Index M, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  Eigen::MatrixXd A(M, M / 4);
  for (Eigen::Index i = 0; i < A.size(); ++i) A.data()[i] = gauss(rng);
  Eigen::MatrixXd C =
      A * A.transpose() / static_cast<double>(M / 4) + Eigen::MatrixXd::Identity(M, M);
  const Eigen::VectorXd d = C.diagonal().cwiseSqrt().cwiseInverse();
  return d.asDiagonal() * C * d.asDiagonal();
}

// A run-like measurement of the stripe averages t: G pseudo-values drawn with covariance G D R D
// around t, the n part of each shifted to conserve the disks exactly (as a run's n does).
struct Synthetic {
  const TheoryStripes& t;
  StripeGrid grid;
  const Scene& s;
  int G;
  Eigen::MatrixXd root;  // of the pseudo-values' covariance
  Eigen::VectorXd mean, sigma;
  Synthetic(const TheoryStripes& th, const StripeGrid& g, const Scene& sc, int groups)
      : t(th), grid(g), s(sc), G(groups) {
    const int K = g.size();
    mean.resize(5 * K), sigma.resize(5 * K);
    double qmax = 0;
    for (double q : t.q) qmax = std::max(qmax, std::abs(q));
    const std::vector<double>* fields[] = {&t.T, &t.n, &t.q, &t.zeta, &t.p};
    const double rel[] = {3e-3, 2e-3, 2e-2, 1e-2, 2e-3};
    for (int f = 0; f < 5; ++f)
      for (int k = 0; k < K; ++k) {
        mean(f * K + k) = (*fields[f])[k];
        sigma(f * K + k) = rel[f] * (f == 2 ? qmax : std::abs((*fields[f])[k]));
      }
    const Eigen::MatrixXd cov =
        sigma.asDiagonal() * correlation(5 * K, 7) * sigma.asDiagonal() * double(G);
    root = cov.llt().matrixL();
  }
  Observed draw(std::mt19937_64& rng) const {
    std::normal_distribution<double> gauss;
    const int K = grid.size();
    Eigen::MatrixXd Y(G, 5 * K);
    for (int g = 0; g < G; ++g) {
      Eigen::VectorXd z(5 * K);
      for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = gauss(rng);
      Eigen::VectorXd y = root * z;
      const double dn = y.segment(K, K).mean();
      y.segment(K, K).array() -= dn;
      Y.row(g) = (mean + y).transpose();
    }
    const Eigen::VectorXd m = Y.colwise().mean().transpose();
    const Eigen::VectorXd e =
        ((Y.rowwise() - m.transpose()).colwise().squaredNorm() / (G - 1.0) / G).cwiseSqrt();
    Observed o;
    o.grid = grid;
    std::vector<double>* v[] = {&o.T, &o.n, &o.q, &o.zeta, &o.p};
    std::vector<double>* ve[] = {&o.T_err, &o.n_err, &o.q_err, &o.zeta_err, &o.p_err};
    o.samples.groups = G;
    for (int f = 0; f < 5; ++f) {
      for (int k = 0; k < K; ++k) v[f]->push_back(m(f * K + k)), ve[f]->push_back(e(f * K + k));
      for (int g = 0; g < G; ++g) {
        std::vector<double> row(K);
        for (int k = 0; k < K; ++k) row[k] = Y(g, f * K + k);
        o.samples.field[f].push_back(row);
      }
    }
    for (int k = 0; k < K; ++k) o.f.push_back(grid.accessible_fraction(k, s.x_left(), s.x_right()));
    o.T0 = t.T0, o.P = t.P;
    return o;
  }
};
}  // namespace

// Replicas of a run from the closure's own solution: the calibrated chi^2 follows chi2_dof.
void null_test(const Scene& s, const char* what, int replicas) {
  const StripeGrid g(s.Lx, 20, false);
  const TheoryStripes t =
      theory_on_stripes(s.bc.family == BoundaryFamily::Measured
                            ? with_overrides(s, {"boundary.family=\"exact-flux\""})
                            : s,
                        g);
  const Synthetic syn(t, g, s, 32);
  std::mt19937_64 rng(11);
  std::vector<double> p, chi2;
  int dof = 0;
  for (int r = 0; r < replicas; ++r) {
    const Comparison c = compare_run(s, syn.draw(rng), 2.0, 200);
    p.push_back(c.p_value()), chi2.push_back(c.bulk_test.chi2), dof = c.bulk_test.dof;
  }
  double mean = 0;
  for (double x : chi2) mean += x / replicas;
  // The mean of chi2/dof over the replicas has standard error sqrt(2 / (dof replicas)): 5 % is 3.5
  // of them at 48 dof (exact-flux) and 2.7 at 29 (measured).
  EXPECT_NEAR(mean / dof, 1.0, 0.05) << what;
  EXPECT_GT(synthetic_runs::ks_uniform_p(p), 0.01) << what;
  std::printf("%s: mean chi2/dof %.4f over %d replicas (dof %d), KS p %.3f\n", what, mean / dof,
              replicas, dof, synthetic_runs::ks_uniform_p(p));
}

TEST(CalibratedChi2, ExactFluxNullFollowsChiSquare) { null_test(scene(0.99), "exact-flux", 200); }

TEST(CalibratedChi2, MeasuredFamilyNullFollowsChiSquare) {
  null_test(scene(0.99, "[boundary]\nfamily = \"measured\"\n"), "measured", 200);
}

// The reported resolution is the half-power step within 15 %: data made with kappa scaled by
// 1 + 0.85 resolution are rejected at p = 0.01 in fewer than half of the replicas, by 1 + 1.15
// resolution in more than half.
TEST(CalibratedChi2, ResolutionIsTheHalfPowerStepWithin15Percent) {
  const Scene s = scene(0.99);
  const StripeGrid g(s.Lx, 20, false);
  const Synthetic null(theory_on_stripes(s, g), g, s, 32);
  std::mt19937_64 rng(5);
  // Each run estimates its own resolution; their median stands for the true covariance's.
  std::vector<double> res;
  for (int r = 0; r < 9; ++r)
    res.push_back(compare_run(s, null.draw(rng), 2.0, 400).kappa_resolution());
  std::nth_element(res.begin(), res.begin() + 4, res.end());
  const double median = res[4];
  ASSERT_GT(median, 0);
  const int replicas = 200;
  for (double factor : {0.85, 1.15}) {
    const TheoryStripes t = theory_on_stripes(
        with_overrides(s, {fmt::format("closure.kappa_scale={:.17g}", 1 + factor * median)}), g);
    const Synthetic alt(t, g, s, 32);
    int rejected = 0;
    for (int r = 0; r < replicas; ++r)
      rejected += compare_run(s, alt.draw(rng), 2.0, 200, false).p_value() < 0.01;
    const double power = rejected / double(replicas);
    std::printf("resolution %.4f x %.2f: power %.3f over %d replicas\n", median, factor, power,
                replicas);
    // Binomial(200, p) near p = 1/2: standard deviation 0.035.
    if (factor < 1)
      EXPECT_LT(power, 0.5) << factor;
    else
      EXPECT_GT(power, 0.5) << factor;
  }
}
