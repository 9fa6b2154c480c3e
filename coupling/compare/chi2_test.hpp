// A calibrated chi^2 test of residuals r = P (m - E m) with the covariance of the measured
// components m estimated from G pseudo-values (for G < M + 3 components its correlations shrunk
// toward zero: Schafer & Strimmer, Stat. Appl. Genet. Mol. Biol. 4, 32 (2005), target D): chi2 = r'
// (P S P')^+ r on the range of P, dof = its rank. With known errors chi2 follows chi2_dof. An
// estimated covariance inflates it: unshrunk, it is Hotelling's T^2 and its F distribution gives
// the p-value; shrunk, the null distribution of the same estimator is drawn by Monte Carlo from the
// estimate (the draws' fraction above the value, or in the far tail a c F(dof, nu2) matched to
// their moments). The power: the smallest step s along an alternative direction that reaches p =
// 0.01 with probability 1/2 (noncentral chi^2 for known errors, the same draws otherwise).
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "coupling/compare/chi2_result.hpp"

namespace granflux {

struct Chi2Problem {
  Eigen::VectorXd r;      // residuals (p)
  Eigen::MatrixXd P;      // p x M: residuals as a linear map of the measured components
  Eigen::MatrixXd Y;      // G x M pseudo-values of the measured components; empty: sigma is exact
  Eigen::VectorXd sigma;  // M errors, used when Y is empty
  Eigen::VectorXd direction;  // p: dr/ds of an alternative (empty: no resolution)
};

// The covariance of the mean of the rows of Y (G x M), shrunk when G < M + 3, and lambda.
Eigen::MatrixXd shrunk_mean_covariance(const Eigen::MatrixXd& Y, double* lambda = nullptr);

// P(chi'^2_dof(lambda) > x) of the noncentral chi^2, as a Poisson(lambda/2) mixture of central
// ones.
double noncentral_chi2_Q(double x, int dof, double lambda);
// The noncentrality at which a chi2_dof test at level `alpha` rejects with probability 1/2: the
// power of known errors and of tests combined over independent runs.
double half_power_noncentrality(int dof, double alpha = 0.01);

// draws: Monte Carlo samples of the null for an estimated covariance (fixed seed: same input, same
// bits). No residuals give an empty result.
Chi2Result chi2_test(const Chi2Problem& problem, int draws = 1000, std::uint64_t seed = 1);

}  // namespace granflux
