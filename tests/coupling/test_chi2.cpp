// The calibrated chi^2 test on fixed inputs against textbook values: the covariance of a mean, the
// shrinkage of correlations only, chi^2 and its p-value with known errors, constraints, combined
// runs.
#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coupling/compare/chi2_test.hpp"

using namespace granflux;

TEST(Chi2Test, SampleCovarianceIsKeptWithEnoughGroups) {
  // Textbook: the covariance of the mean of G samples is S/G with S the sample covariance (divisor
  // G - 1).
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
  EXPECT_EQ(C.llt().info(), Eigen::Success);  // invertible although G < M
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
  EXPECT_NEAR(c.resolution,
              0.1 / 2 * std::sqrt(half_power_noncentrality(40) / half_power_noncentrality(10)),
              1e-12);
  EXPECT_GT(c.resolution, 0.1 / 2);
  // One dof: chi'^2 = (Z + sqrt(lambda))^2 exceeds z^2 (z = 2.5758, p = 0.01) half the time at
  // sqrt(lambda) = z, up to P(Z < -2z) = 1.3e-7.
  const double z = gsl_cdf_ugaussian_Qinv(0.005);
  EXPECT_NEAR(half_power_noncentrality(1), z * z, 1e-5);
}

TEST(Chi2Test, NoncentralChiSquareIsAShiftedNormalInOneDof) {
  for (double lam : {0.0, 1.0, 9.0, 40.0})
    for (double x : {0.5, 4.0, 20.0}) {
      const double exact = gsl_cdf_ugaussian_Q(std::sqrt(x) - std::sqrt(lam)) +
                           gsl_cdf_ugaussian_P(-std::sqrt(x) - std::sqrt(lam));
      EXPECT_NEAR(noncentral_chi2_Q(x, 1, lam), exact, 1e-12) << lam << " " << x;
    }
  EXPECT_NEAR(noncentral_chi2_Q(7.0, 5, 0.0), gsl_cdf_chisq_Q(7.0, 5), 1e-15);
}

TEST(Chi2Test, KnownErrorsGiveTheNoncentralResolution) {
  // One residual of known error 2 and a direction moving it by 4 per unit step: noncentrality 4
  // s^2.
  Chi2Problem pr;
  pr.r = Eigen::VectorXd::Constant(1, 0.3);
  pr.P = Eigen::MatrixXd::Identity(1, 1);
  pr.sigma = Eigen::VectorXd::Constant(1, 2.0);
  pr.direction = Eigen::VectorXd::Constant(1, 4.0);
  const Chi2Result r = chi2_test(pr);
  EXPECT_EQ(r.draws, 0);
  EXPECT_NEAR(r.resolution, gsl_cdf_ugaussian_Qinv(0.005) / 2, 1e-6);
}
