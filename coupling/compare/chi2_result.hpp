// The outcome of a calibrated chi^2 test (chi2_test.hpp): chi^2 and its degrees of freedom, the
// p-value, the null distribution's moments, the covariance's shrinkage and the test's power. Plain
// data, for the headers that report a verdict without computing one.
#pragma once
#include <string>
#include <vector>

namespace granflux {

struct Chi2Result {
  int points = 0, dof = 0, groups = 0, draws = 0;
  double chi2 =
      0;  // calibrated: the chi2_dof quantile of p_value (follows chi2_dof under the null)
  double chi2_raw = 0;  // with the estimated covariance
  double p_value = 1;
  double null_mean = 0, null_sd = 0;  // of chi2_raw under the null
  double shrinkage = 0;               // lambda of the correlations: 0 none, 1 diagonal
  double resolution = -1;  // |s| rejected at p = 0.01 with probability 1/2 (-1: no direction)
  double chi2_dof() const { return dof > 0 ? chi2 / dof : 0; }
  std::string covariance() const;  // how the covariance was obtained, for every result that uses it
};

// Several independent tests of the same alternative combined: chi2 and dof add, and so do the
// noncentralities per unit step, lambda*(dof_k) / resolution_k^2.
Chi2Result combine_tests(const std::vector<Chi2Result>& tests);
// "rejected (p = ...)" or "consistent within +-x % in <in> (p = ...)": a verdict is never "passes".
// in: what the resolution's step scales (kappa for the bulk tests).
std::string verdict(const Chi2Result& t, const std::string& in = "kappa");

}  // namespace granflux
