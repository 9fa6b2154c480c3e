// Weighted least squares for kappa and mu (see transport_fit.hpp).
#include "coupling/transport_fit.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/error.hpp"

namespace granflux {

GradientData gradients(const Observed& o) {
  if (o.T.empty() || o.n.empty() || o.q.empty())
    throw InputError("fit: the run must have measured T, n and q_x (observers T, q_kin, q_int)");
  GradientData g;
  const int n = o.grid.size();
  const double h = 2.0 * o.grid.width();
  for (int k = 1; k + 1 < n; ++k) {
    if (o.f[k - 1] < 1 || o.f[k] < 1 || o.f[k + 1] < 1) continue;
    g.x.push_back(o.grid.centre(k));
    g.q.push_back(o.q[k]), g.q_err.push_back(o.q_err[k]);
    g.dT.push_back((o.T[k + 1] - o.T[k - 1]) / h);
    g.dT_err.push_back(std::hypot(o.T_err[k + 1], o.T_err[k - 1]) / h);
    g.dn.push_back((o.n[k + 1] - o.n[k - 1]) / h);
    g.dn_err.push_back(std::hypot(o.n_err[k + 1], o.n_err[k - 1]) / h);
  }
  return g;
}

std::vector<std::string> fit_regions() { return {"whole", "inner", "outer"}; }

TransportFit fit_transport(const GradientData& g, const std::string& region, double Lx, bool require_gradients) {
  TransportFit r;
  r.region = region;
  std::vector<size_t> use;
  for (size_t i = 0; i < g.x.size(); ++i) {
    const bool inner = std::abs(g.x[i]) < Lx / 4;
    if (region == "whole" || (region == "inner" && inner) || (region == "outer" && !inner)) use.push_back(i);
  }
  r.points = static_cast<int>(use.size());
  if (r.points < 3)
    throw InputError(fmt::format("fit: region '{}' has {} usable stripes (need at least 3; use narrower stripes)",
                                 region, r.points));
  if (require_gradients) {
    // Both gradients zero within their errors (an equilibrium or undriven run): nothing to fit.
    double zT = 0, zn = 0;
    for (size_t i : use) zT += std::pow(g.dT[i] / g.dT_err[i], 2), zn += std::pow(g.dn[i] / g.dn_err[i], 2);
    const double d = static_cast<double>(use.size()), limit = d + 3.29 * std::sqrt(2.0 * d);  // 99.9 % of chi^2
    if (zT < limit && zn < limit)
      throw InputError(fmt::format("fit: in region '{}' dT/dx and dn/dx vanish within their errors (chi^2 {:.3g} and "
                                   "{:.3g} for {} stripes): kappa and mu cannot be fitted from this run",
                                   region, zT, zn, use.size()));
  }
  Eigen::MatrixXd A(use.size(), 2);
  Eigen::VectorXd b(use.size()), w(use.size());
  for (size_t i = 0; i < use.size(); ++i) {
    A(i, 0) = -g.dT[use[i]], A(i, 1) = -g.dn[use[i]], b(i) = g.q[use[i]];
    if (!(g.q_err[use[i]] > 0)) throw InputError("fit: a heat-flux error bar is zero; the run is too short");
  }
  Eigen::Vector2d p(0, 0);
  Eigen::Matrix2d cov;
  for (int it = 0; it < 50; ++it) {
    for (size_t i = 0; i < use.size(); ++i) {
      const size_t k = use[i];
      w(i) = 1.0 / (std::pow(g.q_err[k], 2) + std::pow(p(0) * g.dT_err[k], 2) + std::pow(p(1) * g.dn_err[k], 2));
    }
    const Eigen::MatrixXd Aw = w.cwiseSqrt().asDiagonal() * A;
    const Eigen::VectorXd bw = w.cwiseSqrt().asDiagonal() * b;
    const Eigen::Matrix2d N = Aw.transpose() * Aw;
    const Eigen::Vector2d next = N.ldlt().solve(Aw.transpose() * bw);
    cov = N.inverse();
    const bool done = (next - p).cwiseAbs().maxCoeff() < 1e-12 * (1 + next.cwiseAbs().maxCoeff());
    p = next;
    if (done) break;
  }
  r.kappa = p(0), r.mu = p(1);
  r.kappa_err = std::sqrt(cov(0, 0)), r.mu_err = std::sqrt(cov(1, 1));
  r.covariance = cov(0, 1);
  r.correlation = cov(0, 1) / (r.kappa_err * r.mu_err);
  Eigen::MatrixXd Aw = w.cwiseSqrt().asDiagonal() * A;
  for (int c = 0; c < 2; ++c) Aw.col(c) /= std::max(Aw.col(c).norm(), 1e-300);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Aw);
  r.condition = svd.singularValues()(0) / std::max(svd.singularValues()(1), 1e-300);
  double chi2 = 0;
  for (size_t i = 0; i < use.size(); ++i) chi2 += w(i) * std::pow(b(i) - A.row(i).dot(p), 2);
  r.chi2_dof = r.points > 2 ? chi2 / (r.points - 2) : 0;
  if (std::abs(r.correlation) > 0.95 || r.condition > 30) {
    r.ill_conditioned = true;
    r.warning = fmt::format("ill-conditioned: dT/dx and dn/dx are nearly proportional (condition {:.3g}, "
                            "correlation {:+.3f}); kappa and mu cannot be separated well",
                            r.condition, r.correlation);
  }
  return r;
}

TransportFit fit_transport(const RunData& run, const std::string& region, int groups) {
  const GradientData g = gradients(observed_from(run.profiles));
  TransportFit r = fit_transport(g, region, run.scene.Lx);
  const size_t nb = run.measurement->blocks().blocks();
  groups = static_cast<int>(std::min<size_t>(groups, nb));
  if (groups < 4) return r;  // too few blocks for a jackknife
  std::vector<double> kj, mj;
  for (int j = 0; j < groups; ++j) {
    const size_t b0 = nb * j / groups, b1 = nb * (j + 1) / groups;
    GradientData gj = gradients(observed_from(profiles_without(run, b0, b1)));
    // Same weights as the full fit: only the values change between jackknife samples.
    gj.q_err = g.q_err, gj.dT_err = g.dT_err, gj.dn_err = g.dn_err;
    const TransportFit fj = fit_transport(gj, region, run.scene.Lx, false);
    kj.push_back(fj.kappa), mj.push_back(fj.mu);
  }
  auto jk = [&](const std::vector<double>& v) {
    double mean = 0, s = 0;
    for (double x : v) mean += x / v.size();
    for (double x : v) s += (x - mean) * (x - mean);
    return std::sqrt((v.size() - 1.0) / v.size() * s);
  };
  r.kappa_jk_err = jk(kj), r.mu_jk_err = jk(mj);
  return r;
}

}  // namespace granflux
