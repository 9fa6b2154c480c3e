// Calibrated chi^2 test (see chi2_test.hpp).
#include "coupling/compare/chi2_test.hpp"

#include <fmt/format.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace granflux {

Eigen::MatrixXd shrunk_mean_covariance(const Eigen::MatrixXd& Y, double* lambda) {
  const Eigen::Index G = Y.rows(), M = Y.cols();
  const double g = static_cast<double>(G);
  Eigen::MatrixXd X = Y.rowwise() - Y.colwise().mean();
  const Eigen::VectorXd s = (X.colwise().squaredNorm() / (g - 1)).cwiseSqrt().transpose();
  // A component without spread is exact: zero variance, no correlation.
  const Eigen::VectorXd inv = s.unaryExpr([](double v) { return v > 0 ? 1.0 / v : 0.0; });
  X = X * inv.asDiagonal();
  Eigen::MatrixXd R = X.transpose() * X / (g - 1);
  const Eigen::MatrixXd X2 = X.cwiseAbs2();
  const Eigen::MatrixXd W2 = X2.transpose() * X2;  // sum over samples of x_i^2 x_j^2
  double num = 0, den = 0;
  for (Eigen::Index j = 0; j < M; ++j)
    for (Eigen::Index i = 0; i < M; ++i) {
      if (i == j) continue;
      const double wbar = R(i, j) * (g - 1) / g;
      num += g / std::pow(g - 1, 3) * std::max(W2(i, j) - g * wbar * wbar, 0.0);
      den += R(i, j) * R(i, j);
    }
  // With more samples than components the sample covariance is invertible and kept as it is: a
  // common shrinkage of near-perfect correlations (p_xx across stripes) would invent variance where
  // there is none.
  const double lam = G >= M + 3 ? 0.0 : den > 0 ? std::clamp(num / den, 0.0, 1.0) : 1.0;
  if (lambda) *lambda = lam;
  R *= 1 - lam;
  R.diagonal() = (s.array() > 0).cast<double>().matrix();
  return s.asDiagonal() * R * s.asDiagonal() / g;
}

std::string Chi2Result::covariance() const {
  if (groups == 0) return "diagonal errors (no blocks)";
  return fmt::format(
      "jackknife over {} block groups, correlations shrunk by {:.3f}; p from {} Monte Carlo draws",
      groups, shrinkage, draws);
}

std::string verdict(const Chi2Result& t, const std::string& in) {
  if (t.dof == 0) return "no degrees of freedom";
  if (t.p_value < 1e-300) return "rejected (p < 1e-300)";
  if (t.p_value < 0.01) return fmt::format("rejected (p = {:.2g})", t.p_value);
  if (t.resolution < 0) return fmt::format("consistent (p = {:.2g})", t.p_value);
  return fmt::format("consistent within ±{:.2g} % in {} (p = {:.2g})", 100 * t.resolution, in,
                     t.p_value);
}

namespace {
constexpr double kNoPower = 1e3;  // the resolution reported when the direction moves nothing

// A symmetric square root of a positive semi-definite matrix.
Eigen::MatrixXd sqrt_psd(const Eigen::MatrixXd& A) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
  return es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() *
         es.eigenvectors().transpose();
}

// The smallest eps > 0 with P(a + 2 eps b + eps^2 c > crit) >= 1/2 over the draws, for sign = +-1.
double half_power_step(const std::vector<double>& a, const std::vector<double>& b,
                       const std::vector<double>& c, double crit, double sign) {
  auto power = [&](double eps) {
    size_t hits = 0;
    for (size_t k = 0; k < a.size(); ++k)
      hits += a[k] + 2 * sign * eps * b[k] + eps * eps * c[k] > crit;
    return static_cast<double>(hits) / static_cast<double>(a.size());
  };
  double lo = 0, hi = 1e-3;
  while (power(hi) < 0.5 && hi < kNoPower) lo = hi, hi *= 2;
  if (power(hi) < 0.5) return kNoPower;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (power(mid) >= 0.5 ? hi : lo) = mid;
  }
  return hi;
}
}  // namespace

Chi2Result chi2_test(const Chi2Problem& pr, int draws, std::uint64_t seed) {
  Chi2Result res;
  res.points = static_cast<int>(pr.r.size());
  if (res.points == 0) return res;
  std::vector<Eigen::Index> cols;
  for (Eigen::Index j = 0; j < pr.P.cols(); ++j)
    if (pr.P.col(j).cwiseAbs().maxCoeff() > 0) cols.push_back(j);
  const Eigen::Index M = static_cast<Eigen::Index>(cols.size()), G = pr.Y.rows();
  Eigen::MatrixXd P(pr.P.rows(), M), Y(G, M);
  for (Eigen::Index c = 0; c < M; ++c) {
    P.col(c) = pr.P.col(cols[c]);
    if (G) Y.col(c) = pr.Y.col(cols[c]);
  }
  const bool estimated = G > 0;
  Eigen::MatrixXd S;
  if (estimated) {
    S = shrunk_mean_covariance(Y, &res.shrinkage);
    res.groups = static_cast<int>(G);
  } else {
    Eigen::VectorXd v(M);
    for (Eigen::Index c = 0; c < M; ++c) v(c) = std::pow(pr.sigma(cols[c]), 2);
    S = v.asDiagonal();
  }
  // The range of the residual covariance: constraints (an imposed disk count, N itself) leave null
  // directions.
  const Eigen::MatrixXd C = P * S * P.transpose();
  const Eigen::VectorXd d =
      C.diagonal().unaryExpr([](double v) { return v > 0 ? 1.0 / std::sqrt(v) : 0.0; });
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(d.asDiagonal() * C * d.asDiagonal());
  const double top = es.eigenvalues().maxCoeff();
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
    if (es.eigenvalues()(i) > 1e-6 * top) keep.push_back(i);
  res.dof = static_cast<int>(keep.size());
  if (res.dof == 0) return res;
  Eigen::MatrixXd T(res.dof, res.points);
  Eigen::VectorXd lam(res.dof);
  for (int i = 0; i < res.dof; ++i)
    T.row(i) = es.eigenvectors().col(keep[i]).transpose() * d.asDiagonal(),
    lam(i) = es.eigenvalues()(keep[i]);
  const Eigen::VectorXd u = T * pr.r;
  res.chi2_raw = u.cwiseAbs2().cwiseQuotient(lam).sum();

  const bool with_direction = pr.direction.size() == pr.r.size();
  const Eigen::VectorXd td = with_direction ? Eigen::VectorXd(T * pr.direction) : Eigen::VectorXd();

  if (!estimated) {  // known errors: chi2_dof exactly, and a noncentral chi2 under the alternative
    res.chi2 = res.chi2_raw, res.p_value = gsl_cdf_chisq_Q(res.chi2, res.dof);
    res.null_mean = res.dof, res.null_sd = std::sqrt(2.0 * res.dof);
    if (with_direction) {
      const double per_step = td.cwiseAbs2().cwiseQuotient(lam).sum();
      res.resolution =
          per_step > 0 ? std::min(std::sqrt(half_power_noncentrality(res.dof) / per_step), kNoPower)
                       : kNoPower;
    }
    return res;
  }

  // The null distribution of the same statistic, with the covariance re-estimated, drawn from the
  // estimate.
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  const Eigen::MatrixXd root = sqrt_psd(S * static_cast<double>(G));
  const Eigen::MatrixXd TP = T * P;
  std::vector<double> a(draws), b(draws), c(draws);
  res.draws = draws;
  Eigen::MatrixXd Z(G, M);
  for (int k = 0; k < draws; ++k) {
    for (Eigen::Index j = 0; j < M; ++j)
      for (Eigen::Index i = 0; i < G; ++i) Z(i, j) = normal(rng);
    const Eigen::MatrixXd Yk = Z * root;
    const Eigen::VectorXd uk = TP * Yk.colwise().mean().transpose();
    const Eigen::LLT<Eigen::MatrixXd> llt(TP * shrunk_mean_covariance(Yk) * TP.transpose());
    const Eigen::VectorXd w = llt.solve(uk);
    a[k] = uk.dot(w);
    if (with_direction) b[k] = td.dot(w), c[k] = td.dot(llt.solve(td));
  }
  double mean = 0, var = 0;
  for (double x : a) mean += x / draws;
  for (double x : a) var += (x - mean) * (x - mean) / (draws - 1);
  res.null_mean = mean, res.null_sd = std::sqrt(var);
  // Without shrinkage the statistic is Hotelling's T^2 of G pseudo-values in dof dimensions,
  // exactly dof (G - 1)/(G - dof) F(dof, G - dof) for Gaussian ones. With shrinkage, the null as
  // the same family, c F(dof, nu2), matched to the draws' first two moments (var/mean^2 = 2 (dof +
  // nu2 - 2) / (dof (nu2 - 4))), or as c chi2_nu when the draws are lighter-tailed than any F.
  const double d1 = res.dof, R = var / (mean * mean);
  double c_scale = 0, d2 = 0, nu = 0;
  const bool hotelling = res.shrinkage == 0 && G > res.dof;
  if (hotelling) {
    d2 = static_cast<double>(G - res.dof), c_scale = d1 * (G - 1.0) / d2;
  } else if (R * d1 > 2 * (1 + 1e-9)) {
    d2 = (4 * R * d1 + 2 * d1 - 4) / (R * d1 - 2), c_scale = mean * (d2 - 2) / d2;
  } else {
    c_scale = var / (2 * mean), nu = 2 * mean * mean / var;
  }
  auto tail_Q = [&](double x) {
    return d2 > 0 ? gsl_cdf_fdist_Q(x / c_scale, d1, d2) : gsl_cdf_chisq_Q(x / c_scale, nu);
  };
  if (hotelling) {
    res.p_value = tail_Q(res.chi2_raw);
  } else {
    // The draws' own fraction above chi2_raw where at least 10 of them lie there; the matched tail
    // beyond.
    const auto above =
        std::count_if(a.begin(), a.end(), [&](double x) { return x >= res.chi2_raw; });
    res.p_value = above >= 10 ? static_cast<double>(above) / draws
                              : std::min(tail_Q(res.chi2_raw), 10.0 / draws);
  }
  res.chi2 = res.p_value > 1e-300 ? gsl_cdf_chisq_Qinv(res.p_value, res.dof)
                                  : res.chi2_raw * res.dof / mean;
  if (with_direction) {
    const double crit = d2 > 0 ? c_scale * gsl_cdf_fdist_Qinv(0.01, d1, d2)
                               : c_scale * gsl_cdf_chisq_Qinv(0.01, nu);
    res.resolution =
        std::max(half_power_step(a, b, c, crit, +1), half_power_step(a, b, c, crit, -1));
  }
  return res;
}

double noncentral_chi2_Q(double x, int dof, double lambda) {
  // A Poisson(lambda/2) mixture of central chi2 with dof + 2j degrees of freedom.
  if (!(lambda > 0)) return gsl_cdf_chisq_Q(x, dof);
  const double h = lambda / 2;
  const int last = static_cast<int>(h + 12 * std::sqrt(h) + 30);
  double q = 0;
  for (int j = 0; j <= last; ++j)
    q += gsl_ran_poisson_pdf(static_cast<unsigned>(j), h) * gsl_cdf_chisq_Q(x, dof + 2.0 * j);
  return q;
}

double half_power_noncentrality(int dof, double alpha) {
  const double crit = gsl_cdf_chisq_Qinv(alpha, dof);
  double lo = 0, hi = 1;
  while (noncentral_chi2_Q(crit, dof, hi) < 0.5) lo = hi, hi *= 2;
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    (noncentral_chi2_Q(crit, dof, mid) >= 0.5 ? hi : lo) = mid;
  }
  return hi;
}

Chi2Result combine_tests(const std::vector<Chi2Result>& tests) {
  Chi2Result c;
  double per_step = 0;
  bool resolved = true;
  for (const auto& t : tests) {
    c.points += t.points, c.dof += t.dof, c.chi2 += t.chi2, c.chi2_raw += t.chi2_raw,
        c.draws += t.draws;
    c.groups += t.groups;
    resolved = resolved && t.resolution > 0;
    if (t.resolution > 0 && t.dof > 0)
      per_step += half_power_noncentrality(t.dof) / (t.resolution * t.resolution);
  }
  if (c.dof == 0) return c;
  c.p_value = gsl_cdf_chisq_Q(c.chi2, c.dof);
  c.resolution =
      resolved && per_step > 0 ? std::sqrt(half_power_noncentrality(c.dof) / per_step) : -1;
  return c;
}

}  // namespace granflux
