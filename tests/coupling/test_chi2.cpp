// The calibrated chi^2 test on fixed inputs against textbook values: the covariance of a mean, the
// shrinkage of correlations only, chi^2 and its p-value with known errors, constraints, combined runs.
#include <gtest/gtest.h>
#include <gsl/gsl_cdf.h>

#include <cmath>
#include <random>

#include "coupling/chi2_test.hpp"

using namespace granflux;

TEST(Chi2Test, SampleCovarianceIsKeptWithEnoughGroups) {
  // Textbook: the covariance of the mean of G samples is S/G with S the sample covariance (divisor G - 1).
  Eigen::MatrixXd Y(6, 2);
  Y << 1, 2, 2, 1, 4, 5, 3, 3, 0, 1, 2, 0;
  double lam = -1;
  const Eigen::MatrixXd C = shrunk_mean_covariance(Y, &lam);
  // Column means 2 and 2; sums of squares 10 and 16, cross sum 9.
  EXPECT_EQ(lam, 0.0);
  EXPECT_NEAR(C(0, 0), 10.0 / 5 / 6, 1e-15);
  EXPECT_NEAR(C(1, 1), 16.0 / 5 / 6, 1e-15);
  EXPECT_NEAR(C(0, 1), 9.0 / 5 / 6, 1e-15);
}

TEST(Chi2Test, FewGroupsShrinkTheCorrelationsOnly) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss;
  Eigen::MatrixXd Y(8, 20);
  for (Eigen::Index i = 0; i < Y.size(); ++i) Y.data()[i] = gauss(rng);
  double lam = 0;
  const Eigen::MatrixXd C = shrunk_mean_covariance(Y, &lam);
  const Eigen::MatrixXd X = Y.rowwise() - Y.colwise().mean();
  const Eigen::MatrixXd S = X.transpose() * X / 7.0 / 8.0;
  EXPECT_GT(lam, 0.3);  // independent columns: most of the sample correlation is noise
  EXPECT_LE(lam, 1.0);
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(C(i, i), S(i, i), 1e-14);
  EXPECT_NEAR(C(0, 1), (1 - lam) * S(0, 1), 1e-14);
  EXPECT_GT(C.llt().info() == Eigen::Success, 0);  // invertible although G < M
}

TEST(Chi2Test, KnownErrorsGiveTheTextbookChiSquare) {
  Chi2Problem pr;
  pr.r = Eigen::Vector3d(1.0, -2.0, 0.5);
  pr.P = Eigen::Matrix3d::Identity();
  pr.sigma = Eigen::Vector3d(1.0, 2.0, 0.25);
  const Chi2Result r = chi2_test(pr, 100);
  EXPECT_EQ(r.dof, 3);
  EXPECT_NEAR(r.chi2_raw, 1 + 1 + 4, 1e-12);
  EXPECT_NEAR(r.p_value, gsl_cdf_chisq_Q(6.0, 3), 1e-12);
  EXPECT_NEAR(r.chi2, 6.0, 1e-9);
  // A constraint (the residuals sum to zero) removes one degree of freedom.
  pr.P = Eigen::Matrix3d::Identity() - Eigen::Matrix3d::Constant(1.0 / 3);
  pr.r = pr.P * pr.r;
  EXPECT_EQ(chi2_test(pr, 100).dof, 2);
}

TEST(Chi2Test, CombinedRunsAddChiSquareAndNoncentrality) {
  Chi2Result a;
  a.dof = 10, a.chi2 = 12, a.resolution = 0.1;
  const Chi2Result c = combine_tests({a, a, a, a});
  EXPECT_EQ(c.dof, 40);
  EXPECT_NEAR(c.p_value, gsl_cdf_chisq_Q(48, 40), 1e-12);
  // Four runs carry four times the noncentrality per step; the larger dof costs some of it back.
  EXPECT_NEAR(c.resolution, 0.1 / 2 * std::sqrt(half_power_noncentrality(40) / half_power_noncentrality(10)), 1e-12);
  EXPECT_GT(c.resolution, 0.1 / 2);
  // One dof: chi'^2 = (Z + sqrt(lambda))^2 exceeds 6.635 (p = 0.01) half the time at sqrt(lambda) = 2.576.
  EXPECT_NEAR(half_power_noncentrality(1) / 6.635, 1.0, 0.05);
}

