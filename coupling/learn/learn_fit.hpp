// One learnt function as a linear model over runs: at each stripe y = sum_a f_a sum_j c_aj B_j(phi,
// alpha) + noise, the B_j the Legendre basis of learnt_model.hpp and f_a known factors (1 for p*
// and zeta; -kappa_base T' and -mu_base n' for the heat flux). Weighted least squares with each
// run's covariance of the residual r = y - X c from its jackknife pseudo-values (shrunk when the
// groups are few, chi2_test.hpp), a Gaussian prior of width `prior_width` on every coefficient,
// iterated so that the covariance is the residual's at the fitted c, and corrected for the noise
// the regressors share with y (the measured gradients; Fuller 1987). Runs are independent. The
// basis size is chosen by cross-validation over runs: each run predicted by the fit to the others.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace granflux {

// One run's rows for one function: row 0 its mean, rows 1..G leave one block group out.
struct FunctionRows {
  int K = 0, G = 0, m = 0;  // stripes, groups, factors
  double alpha = 1;
  std::vector<double> y, phi;  // (G + 1) K
  std::vector<double> f;       // (G + 1) K m
  double yv(int row, int k) const { return y[row * K + k]; }
};

struct Basis {
  int degree_phi = -1, degree_alpha = 0;  // -1: no correction
  double phi_lo = 0, phi_hi = 1, alpha_lo = 1, alpha_hi = 1;
  std::vector<bool> factors;  // which factors carry a correction
  int size() const { return degree_phi < 0 ? 0 : (degree_phi + 1) * (degree_alpha + 1); }
  int parameters() const;
  std::vector<double> values(double phi, double alpha) const;
};

struct LinearRun {
  Eigen::VectorXd y;   // K
  Eigen::MatrixXd X;   // K x P
  Eigen::MatrixXd Yp;  // G x K pseudo-values of y
  Eigen::MatrixXd Xp;  // (G K) x P pseudo-values of X, row g K + k
};
LinearRun linear_run(const FunctionRows& rows, const Basis& basis);

struct LinearFit {
  Eigen::VectorXd c;
  Eigen::MatrixXd covariance;
  double chi2 = 0;  // with the estimated covariance at the fitted c
  int points = 0, parameters = 0;
  bool corrected = false;  // the errors-in-variables correction applied (else plain least squares)
  int dof() const { return points - parameters; }
};
LinearFit fit_linear(const std::vector<const LinearRun*>& runs, double prior_width,
                     int iterations = 3);
// r' C(c)^-1 r of a run at c (C at c): its misfit.
double run_chi2(const LinearRun& run, const Eigen::VectorXd& c);

struct CrossValidation {
  Basis basis;
  double chi2 = 0;  // sum over runs of each run's chi2 under the fit to the others
  int points = 0;
};
CrossValidation cross_validate(const std::vector<LinearRun>& runs, const Basis& basis,
                               double prior_width);

}  // namespace granflux
