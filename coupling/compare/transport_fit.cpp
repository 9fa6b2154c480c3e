// Weighted least squares for kappa and mu (see transport_fit.hpp).
#include "coupling/compare/transport_fit.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>

#include "continuum/closure_registry.hpp"
#include "core/error.hpp"
#include "coupling/compare/theory_stripes.hpp"
#include "particles/measurement.hpp"

namespace granflux {

GradientData gradients(const Observed& o) {
  if (o.T.empty() || o.n.empty() || o.q.empty())
    throw InputError("fit: the run must have measured T, n and q_x (observers T, q_kin, q_int)");
  GradientData g;
  const int n = o.grid.size();
  const double h = 2.0 * o.grid.width();
  for (int k = 1; k + 1 < n; ++k) {
    const double full =
        1 - 1e-9;  // reachable fractions carry round-off (edges of n stripes of Lx/n)
    if (o.f[k - 1] < full || o.f[k] < full || o.f[k + 1] < full) continue;
    g.x.push_back(o.grid.centre(k)), g.stripe.push_back(k);
    g.q.push_back(o.q[k]), g.q_err.push_back(o.q_err[k]);
    g.dT.push_back((o.T[k + 1] - o.T[k - 1]) / h);
    g.dT_err.push_back(std::hypot(o.T_err[k + 1], o.T_err[k - 1]) / h);
    g.dn.push_back((o.n[k + 1] - o.n[k - 1]) / h);
    g.dn_err.push_back(std::hypot(o.n_err[k + 1], o.n_err[k - 1]) / h);
  }
  g.h = h, g.T_err_stripes = o.T_err, g.n_err_stripes = o.n_err;
  return g;
}

std::vector<std::string> fit_regions() { return {"whole", "inner", "outer"}; }

namespace {

// The points of a region, at least 3 of them.
std::vector<size_t> region_points(const GradientData& g, const std::string& region, double Lx) {
  std::vector<size_t> use;
  for (size_t i = 0; i < g.x.size(); ++i) {
    const bool inner = std::abs(g.x[i]) < Lx / 4;
    if (region == "whole" || (region == "inner" && inner) || (region == "outer" && !inner))
      use.push_back(i);
  }
  if (use.size() < 3)
    throw InputError(fmt::format(
        "fit: region '{}' has {} usable stripes (need at least 3; use narrower stripes)", region,
        use.size()));
  return use;
}

struct Wls {
  Eigen::VectorXd p, w;
  Eigen::MatrixXd cov;
  double chi2 = 0, condition = 0;
};

// The residuals' covariance V(p) of b - X p.
using ResidualCovariance = std::function<Eigen::MatrixXd(const Eigen::VectorXd& p)>;

// b = X p by weighted least squares, weights 1 / V_ii(p) iterated to convergence. The covariance of
// p: N^-1 (N = X^T W X) for a diagonal V, else the sandwich N^-1 X^T W V W X N^-1.
Wls weighted_fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& b, const ResidualCovariance& V,
                 bool sandwich) {
  const Eigen::Index m = X.rows(), c = X.cols();
  Wls r;
  r.p = Eigen::VectorXd::Zero(c), r.w = Eigen::VectorXd(m);
  for (int it = 0; it < 50; ++it) {
    const Eigen::MatrixXd Vp = V(r.p);
    r.w = Vp.diagonal().cwiseInverse();
    const Eigen::MatrixXd Aw = r.w.cwiseSqrt().asDiagonal() * X;
    const Eigen::VectorXd bw = r.w.cwiseSqrt().asDiagonal() * b;
    const Eigen::MatrixXd N = Aw.transpose() * Aw;
    const Eigen::VectorXd next = N.ldlt().solve(Aw.transpose() * bw);
    r.cov = N.inverse();
    if (sandwich) {
      const Eigen::MatrixXd XW = X.transpose() * r.w.asDiagonal();
      r.cov = r.cov * (XW * Vp * XW.transpose()) * r.cov;
    }
    const bool done = (next - r.p).cwiseAbs().maxCoeff() < 1e-12 * (1 + next.cwiseAbs().maxCoeff());
    r.p = next;
    if (done) break;
  }
  Eigen::MatrixXd Aw = r.w.cwiseSqrt().asDiagonal() * X;
  for (Eigen::Index k = 0; k < c; ++k) Aw.col(k) /= std::max(Aw.col(k).norm(), 1e-300);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Aw);
  r.condition = svd.singularValues()(0) / std::max(svd.singularValues()(c - 1), 1e-300);
  for (Eigen::Index i = 0; i < m; ++i) r.chi2 += r.w(i) * std::pow(b(i) - X.row(i).dot(r.p), 2);
  return r;
}

}  // namespace

double jackknife_error(const std::vector<double>& v) {
  double mean = 0, s = 0;
  for (double x : v) mean += x / v.size();
  for (double x : v) s += (x - mean) * (x - mean);
  return std::sqrt((v.size() - 1.0) / v.size() * s);
}

bool TransportFit::mu_identifiable() const { return std::abs(mu) > std::max(mu_err, mu_jk_err); }

TransportFit fit_transport(const GradientData& g, const std::string& region, double Lx,
                           bool require_gradients) {
  TransportFit r;
  r.region = region;
  const std::vector<size_t> use = region_points(g, region, Lx);
  r.points = static_cast<int>(use.size());
  if (require_gradients) {
    // Both gradients zero within their errors (an equilibrium or undriven run): nothing to fit.
    double zT = 0, zn = 0;
    for (size_t i : use)
      zT += std::pow(g.dT[i] / g.dT_err[i], 2), zn += std::pow(g.dn[i] / g.dn_err[i], 2);
    const double d = static_cast<double>(use.size()),
                 limit = d + 3.29 * std::sqrt(2.0 * d);  // 99.9 % of chi^2
    if (zT < limit && zn < limit)
      throw InputError(fmt::format(
          "fit: in region '{}' dT/dx and dn/dx vanish within their errors (chi^2 {:.3g} and "
          "{:.3g} for {} stripes): kappa and mu cannot be fitted from this run",
          region, zT, zn, use.size()));
  }
  const Eigen::Index m = static_cast<Eigen::Index>(use.size());
  Eigen::MatrixXd X(m, 2), X_err(m, 2);
  Eigen::VectorXd b(m), b_err(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const size_t k = use[i];
    X(i, 0) = -g.dT[k], X(i, 1) = -g.dn[k], X_err(i, 0) = g.dT_err[k], X_err(i, 1) = g.dn_err[k];
    b(i) = g.q[k], b_err(i) = g.q_err[k];
    if (!(g.q_err[k] > 0))
      throw InputError("fit: a heat-flux error bar is zero; the run is too short");
  }
  // The effective variance sigma_q^2 + kappa^2 sigma_T'^2 + mu^2 sigma_n'^2, points as independent.
  const auto V = [&](const Eigen::VectorXd& p) -> Eigen::MatrixXd {
    return (b_err.cwiseAbs2() + X_err.cwiseAbs2() * p.cwiseAbs2()).asDiagonal();
  };
  const Wls w = weighted_fit(X, b, V, false);
  r.kappa = w.p(0), r.mu = w.p(1);
  r.kappa_err = std::sqrt(w.cov(0, 0)), r.mu_err = std::sqrt(w.cov(1, 1));
  r.covariance = w.cov(0, 1);
  r.correlation = w.cov(0, 1) / (r.kappa_err * r.mu_err);
  r.condition = w.condition;
  r.chi2_dof = r.points > 2 ? w.chi2 / (r.points - 2) : 0;
  if (std::abs(r.correlation) > 0.95 || r.condition > 30) {
    r.ill_conditioned = true;
    r.warning = fmt::format(
        "ill-conditioned: dT/dx and dn/dx are nearly proportional (condition {:.3g}, "
        "correlation {:+.3f}); kappa and mu cannot be separated well",
        r.condition, r.correlation);
  }
  return r;
}

AmplitudeFit fit_amplitudes(const GradientData& g, const ClosurePoints& c,
                            const std::string& region, double Lx) {
  const std::vector<size_t> use = region_points(g, region, Lx);
  AmplitudeFit r;
  r.points = static_cast<int>(use.size());
  const Eigen::Index m = r.points, G = static_cast<Eigen::Index>(g.T_err_stripes.size());
  for (size_t i : use) r.B_defined = r.B_defined && c.mu[i] * g.dn[i] != 0;
  const Eigen::Index cols = r.B_defined ? 2 : 1;
  Eigen::MatrixXd X(m, cols);
  Eigen::VectorXd b(m), q_var(m), sigma2(2 * G);  // sigma2: T then n of every stripe
  for (Eigen::Index s = 0; s < G; ++s)
    sigma2(s) = std::pow(g.T_err_stripes[s], 2), sigma2(G + s) = std::pow(g.n_err_stripes[s], 2);
  for (Eigen::Index i = 0; i < m; ++i) {
    const size_t k = use[i];
    if (!(g.q_err[k] > 0))
      throw InputError("fit: a heat-flux error bar is zero; the run is too short");
    X(i, 0) = -c.kappa[k] * g.dT[k];
    if (r.B_defined) X(i, 1) = -c.mu[k] * g.dn[k];
    b(i) = g.q[k], q_var(i) = g.q_err[k] * g.q_err[k];
  }
  // Residual q + A kappa T' + B mu n' to first order in the stripe values T_s, n_s (q_k enters
  // once).
  const auto V = [&](const Eigen::VectorXd& p) -> Eigen::MatrixXd {
    const double A = p(0), B = r.B_defined ? p(1) : 0.0;
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, 2 * G);
    for (Eigen::Index i = 0; i < m; ++i) {
      const size_t k = use[i];
      const int s = g.stripe[k];
      J(i, s + 1) += A * c.kappa[k] / g.h, J(i, s - 1) -= A * c.kappa[k] / g.h;
      J(i, G + s + 1) += B * c.mu[k] / g.h, J(i, G + s - 1) -= B * c.mu[k] / g.h;
      J(i, s) += A * c.kappa_T[k] * g.dT[k] + B * c.mu_T[k] * g.dn[k];
      J(i, G + s) += A * c.kappa_n[k] * g.dT[k] + B * c.mu_n[k] * g.dn[k];
    }
    Eigen::MatrixXd out = J * sigma2.asDiagonal() * J.transpose();
    out.diagonal() += q_var;
    return out;
  };
  const Wls w = weighted_fit(X, b, V, true);
  r.A = w.p(0), r.A_err = std::sqrt(w.cov(0, 0));
  if (r.B_defined) {
    r.B = w.p(1), r.B_err = std::sqrt(w.cov(1, 1)), r.covariance = w.cov(0, 1);
    r.correlation = r.covariance / (r.A_err * r.B_err);
  }
  const Eigen::Index dof = m - cols;
  r.chi2_dof = dof > 0 ? w.chi2 / dof : 0;
  return r;
}

ClosurePoints closure_at_points(const Closure& c, const Observed& o, const GradientData& g) {
  ClosurePoints p;
  for (int k : g.stripe) {
    const AD n(o.n[k], 2, 0), T(o.T[k], 2, 1);
    const Transport<AD> t = c.transport(n, T);
    const AD kappa = t.kappa();
    p.kappa.push_back(kappa.value()), p.mu.push_back(t.mu.value());
    p.kappa_n.push_back(kappa.derivatives()(0)), p.kappa_T.push_back(kappa.derivatives()(1));
    p.mu_n.push_back(t.mu.derivatives()(0)), p.mu_T.push_back(t.mu.derivatives()(1));
  }
  return p;
}

EffectiveConductivity effective_conductivity(const GradientData& g, const ClosurePoints& c) {
  EffectiveConductivity e;
  for (size_t i = 0; i < g.x.size(); ++i) {
    const double d = g.dT[i];
    const double value = -g.q[i] / d,
                 error = std::hypot(g.q_err[i] / d, g.q[i] * g.dT_err[i] / (d * d));
    const double closure = c.kappa[i] + c.mu[i] * g.dn[i] / d;
    if (!(std::abs(d) > 2 * g.dT_err[i]) || !std::isfinite(value + error + closure)) {
      ++e.left_out;
      continue;
    }
    e.x.push_back(g.x[i]), e.value.push_back(value), e.error.push_back(error),
        e.closure.push_back(closure);
  }
  return e;
}

TransportFit fit_transport(const RunData& run, const std::string& region, int groups) {
  const GradientData g = gradients(observed_from(run.profiles));
  TransportFit r = fit_transport(g, region, run.scene.Lx);
  const size_t nb = run.measurement->blocks().blocks();
  groups = static_cast<int>(std::min<size_t>(groups, nb));
  if (groups < 4) return r;  // too few blocks for a jackknife
  std::vector<double> kj, mj;
  for (int j = 0; j < groups; ++j) {
    GradientData gj = gradients(observed_without_group(run, j, groups));
    // Same weights as the full fit: only the values change between jackknife samples.
    gj.q_err = g.q_err, gj.dT_err = g.dT_err, gj.dn_err = g.dn_err;
    const TransportFit fj = fit_transport(gj, region, run.scene.Lx, false);
    kj.push_back(fj.kappa), mj.push_back(fj.mu);
  }
  r.kappa_jk_err = jackknife_error(kj), r.mu_jk_err = jackknife_error(mj);
  return r;
}

std::vector<ClosureCheck> closure_checks(const Scene& scene, const Observed& obs,
                                         std::string& warning) {
  const auto cl = make_closure(scene);
  const GradientData g = gradients(obs);
  const ClosurePoints kc = closure_at_points(*cl, obs, g);
  // The same estimator on the closure's solution averaged over the stripes, with obs's error bars.
  const SteadySolution sol = SteadySolution::solve(scene);
  GradientData gs;
  ClosurePoints kcs;
  warning.clear();
  if (sol.converged()) {
    const TheoryStripes t = theory_on_stripes(sol, obs.grid);
    Observed syn = obs;
    syn.T = t.T, syn.n = t.n, syn.q = t.q;
    gs = gradients(syn);
    kcs = closure_at_points(*cl, syn, gs);
  } else {
    warning = fmt::format("the {} solution of the scene did not converge ({}): no bias estimate",
                          cl->name(), sol.cause());
  }
  std::vector<ClosureCheck> checks;
  for (const auto& region : fit_regions()) {
    ClosureCheck c;
    c.region = region;
    c.amplitude = fit_amplitudes(g, kc, region, scene.Lx);
    if (!gs.x.empty()) {
      c.solved = true;
      const TransportFit fs = fit_transport(gs, region, scene.Lx, false);
      c.kappa_fit = fs.kappa, c.mu_fit = fs.mu;
      const std::vector<size_t> use = region_points(gs, region, scene.Lx);
      for (size_t i : use)
        c.kappa_closure += kcs.kappa[i] / use.size(), c.mu_closure += kcs.mu[i] / use.size();
      c.amplitude_closure = fit_amplitudes(gs, kcs, region, scene.Lx);
    }
    checks.push_back(c);
  }
  return checks;
}

}  // namespace granflux
