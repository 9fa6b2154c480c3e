// Weighted least squares over runs and cross-validation over runs (see learn_fit.hpp).
#include "coupling/learn/learn_fit.hpp"

#include <algorithm>
#include <cmath>

#include "continuum/phi_correction.hpp"
#include "coupling/compare/chi2_test.hpp"

namespace granflux {

int Basis::parameters() const {
  return size() * static_cast<int>(std::count(factors.begin(), factors.end(), true));
}

std::vector<double> Basis::values(double phi, double alpha) const {
  std::vector<double> out;
  if (size() == 0) return out;
  const double u = std::clamp(2 * (phi - phi_lo) / (phi_hi - phi_lo) - 1, -1.0, 1.0);
  const double v = alpha_hi > alpha_lo
                       ? std::clamp(2 * (alpha - alpha_lo) / (alpha_hi - alpha_lo) - 1, -1.0, 1.0)
                       : 0.0;
  std::vector<double> Pu, Pv, d;
  legendre<double>(u, degree_phi + 1, Pu, d);
  legendre<double>(v, degree_alpha + 1, Pv, d);
  for (int j = 0; j <= degree_alpha; ++j)
    for (int i = 0; i <= degree_phi; ++i) out.push_back(Pu[i] * Pv[j]);
  return out;
}

LinearRun linear_run(const FunctionRows& r, const Basis& b) {
  const int K = r.K, G = r.G, P = b.parameters(), S = b.size();
  Eigen::MatrixXd Y(G + 1, K), X((G + 1) * K, P);
  for (int row = 0; row <= G; ++row)
    for (int k = 0; k < K; ++k) {
      Y(row, k) = r.yv(row, k);
      const std::vector<double> B = b.values(r.phi[row * K + k], r.alpha);
      int col = 0;
      for (int a = 0; a < r.m; ++a) {
        if (!b.factors[a]) continue;
        const double f = r.f[(row * K + k) * r.m + a];
        for (int j = 0; j < S; ++j) X(row * K + k, col++) = f * B[j];
      }
    }
  LinearRun out;
  out.y = Y.row(0).transpose(), out.X = X.topRows(K);
  out.Yp.resize(G, K), out.Xp.resize(G * K, P);
  for (int g = 0; g < G; ++g) {
    out.Yp.row(g) = G * Y.row(0) - (G - 1) * Y.row(g + 1);
    out.Xp.middleRows(g * K, K) = G * X.topRows(K) - (G - 1) * X.middleRows((g + 1) * K, K);
  }
  return out;
}

namespace {

// The inverse of the residual's covariance at c (on its range: a stripe without spread leaves a
// null direction).
Eigen::MatrixXd residual_precision(const LinearRun& run, const Eigen::VectorXd& c) {
  const Eigen::Index G = run.Yp.rows(), K = run.Yp.cols();
  Eigen::MatrixXd R = run.Yp;
  if (c.size() > 0)
    for (Eigen::Index g = 0; g < G; ++g) R.row(g) -= (run.Xp.middleRows(g * K, K) * c).transpose();
  const Eigen::MatrixXd C = shrunk_mean_covariance(R);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(C);
  const double top = es.eigenvalues().maxCoeff();
  const Eigen::VectorXd inv =
      es.eigenvalues().unaryExpr([top](double v) { return v > 1e-12 * top ? 1 / v : 0.0; });
  return es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
}

}  // namespace

double run_chi2(const LinearRun& run, const Eigen::VectorXd& c) {
  const Eigen::VectorXd r = c.size() > 0 ? Eigen::VectorXd(run.y - run.X * c) : run.y;
  return r.dot(residual_precision(run, c) * r);
}

LinearFit fit_linear(const std::vector<const LinearRun*>& runs, double prior_width,
                     int iterations) {
  LinearFit fit;
  const Eigen::Index P = runs.empty() ? 0 : runs[0]->X.cols();
  fit.c = Eigen::VectorXd::Zero(P), fit.parameters = static_cast<int>(P);
  for (const LinearRun* r : runs) fit.points += static_cast<int>(r->y.size());
  std::vector<Eigen::MatrixXd> W(runs.size());
  for (int it = 0; it < std::max(iterations, 1); ++it) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Identity(P, P) / (prior_width * prior_width);
    Eigen::MatrixXd Sxx = Eigen::MatrixXd::Zero(P, P);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(P), Sxy = Eigen::VectorXd::Zero(P);
    for (size_t i = 0; i < runs.size(); ++i) {
      const LinearRun& r = *runs[i];
      W[i] = residual_precision(r, fit.c);
      if (P == 0) continue;
      A += r.X.transpose() * W[i] * r.X;
      rhs += r.X.transpose() * W[i] * r.y;
      // The regressors' noise shared with y (both hold the measured gradients): its covariances
      // from the centred pseudo-values, subtracted from the normal equations (Fuller 1987, §2.2),
      // without which the fit is pulled towards the noise.
      const Eigen::Index G = r.Yp.rows(), K = r.Yp.cols();
      if (G < 2) continue;
      Eigen::MatrixXd Xbar = Eigen::MatrixXd::Zero(K, P);
      for (Eigen::Index g = 0; g < G; ++g) Xbar += r.Xp.middleRows(g * K, K) / double(G);
      const Eigen::RowVectorXd ybar = r.Yp.colwise().mean();
      const double norm = 1.0 / (double(G) * double(G - 1));
      for (Eigen::Index g = 0; g < G; ++g) {
        const Eigen::MatrixXd D = r.Xp.middleRows(g * K, K) - Xbar;
        const Eigen::VectorXd e = (r.Yp.row(g) - ybar).transpose();
        Sxx += norm * D.transpose() * W[i] * D;
        Sxy += norm * D.transpose() * W[i] * e;
      }
    }
    if (P == 0) break;
    const Eigen::MatrixXd prior = Eigen::MatrixXd::Identity(P, P) / (prior_width * prior_width);
    const Eigen::MatrixXd H = A - Sxx;
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(H), data(A - prior - Sxx);
    // Where the noise in the regressors is as large as their signal the data's corrected system
    // is not positive definite (the prior must not hide that): plain weighted least squares then.
    if (ldlt.info() == Eigen::Success && data.info() == Eigen::Success &&
        (data.vectorD().array() > 0).all() && (ldlt.vectorD().array() > 0).all()) {
      fit.c = ldlt.solve(rhs - Sxy);
      const Eigen::MatrixXd Hi = ldlt.solve(Eigen::MatrixXd::Identity(P, P));
      fit.covariance = Hi * A * Hi;  // sandwich: the score's covariance is A
      fit.corrected = true;
    } else {
      const Eigen::LDLT<Eigen::MatrixXd> plain(A);
      fit.c = plain.solve(rhs);
      fit.covariance = plain.solve(Eigen::MatrixXd::Identity(P, P));
      fit.corrected = false;
    }
  }
  fit.chi2 = 0;
  for (const LinearRun* r : runs) fit.chi2 += run_chi2(*r, fit.c);
  if (P == 0) fit.covariance.resize(0, 0);
  return fit;
}

CrossValidation cross_validate(const std::vector<LinearRun>& runs, const Basis& basis,
                               double prior_width) {
  CrossValidation cv;
  cv.basis = basis;
  for (size_t out = 0; out < runs.size(); ++out) {
    std::vector<const LinearRun*> train;
    for (size_t i = 0; i < runs.size(); ++i)
      if (i != out) train.push_back(&runs[i]);
    const LinearFit f = fit_linear(train, prior_width);
    cv.chi2 += run_chi2(runs[out], f.c);
    cv.points += static_cast<int>(runs[out].y.size());
  }
  return cv;
}

}  // namespace granflux
