// Theory against measurement: residuals z = (measured - theory)/error per stripe, and calibrated
// chi^2 tests (chi2_test.hpp) with the full covariance of the stripes over the whole box and over
// the bulk (stripes at least `wall_layer` from both walls), their p-values and the kappa
// resolution.
#pragma once
#include <string>
#include <vector>

#include "coupling/compare/chi2_result.hpp"
#include "coupling/compare/measured_boundary.hpp"
#include "coupling/compare/theory_stripes.hpp"
#include "coupling/runs/run_data.hpp"

namespace granflux {

struct FieldComparison {
  std::string name;
  std::vector<double> measured, error, theory, z;  // z: with the diagonal errors, for plots
  double chi2_dof_all = 0, chi2_dof_bulk = 0, worst_z_bulk = 0;  // calibrated chi2 / dof
  int points_all = 0, points_bulk = 0;
  Chi2Result all, bulk_test;
  std::vector<double>
      theory_error;  // measured family: the imposed values' errors propagated (else empty)
  double theory_error_share =
      0;  // mean over the points of sigma_theory^2 / (sigma^2 + sigma_theory^2)
};

struct Comparison {
  std::string closure, closure_status, closure_eos;  // closure_eos: whose p*(phi) the theory used
  std::vector<double> x;
  std::vector<bool> bulk;
  std::vector<FieldComparison> fields;  // T, n, q, zeta, p_xx where measured
  double chi2_dof_all = 0, chi2_dof_bulk = 0, worst_z_bulk = 0;  // T, n and q together (calibrated)
  int points_bulk = 0;                                           // of T, n and q together
  Chi2Result all, bulk_test;  // T, n and q together; bulk_test carries the kappa resolution
  double p_value() const { return bulk_test.p_value; }
  double kappa_resolution() const { return bulk_test.resolution; }
  // "rejected (p = ...)" or "consistent within +-x % in kappa (p = ...)": never "passes".
  std::string verdict() const;
  double wall_layer_share =
      0;  // of the total chi^2 of T, n, q: the part in the stripes outside the bulk
  double T0_measured = 0, T0_measured_err = 0, T0_theory = 0;
  double P_measured = 0, P_measured_err = 0, P_theory = 0, P_theory_err = 0;
  std::string family;            // the boundary family of the theory
  bool measured_family = false;  // then: theory on [x_left, x_right] from the run's values there
  MeasuredBoundary imposed;
  TheoryStripes theory;
  ResultRecord record() const;  // the entry of `compare --json`
  void write(H5File& f) const;  // /compare/<closure>
};
// The file of `granflux compare`: the run's scene, /compare/<closure> per comparison, and
// attributes.
void save_comparisons(const std::string& path, const Scene& scene, const std::string& run_path,
                      double wall_layer, const std::vector<Comparison>& comparisons);

std::vector<bool> bulk_stripes(const StripeGrid& g, double Lx, double wall_layer);
// With boundary.family = measured the theory is solved on the inner interval with the run's T at
// its ends and its disks in between (measured_boundary.hpp); only the stripes in between are
// compared. The residuals' covariance is (S - J W) Sigma (S - J W)': W maps the stripes to the
// imposed values, J (one re-solve per value at +1 sigma) maps those to the theory, so their
// cross-covariance with the scored stripes is carried and the disk count's constraint removes one
// degree of freedom. The covariance Sigma comes from obs.samples (or the diagonal errors when it
// has none). The resolution re-solves with closure.kappa_scale = 1 +- 0.02. draws: Monte Carlo
// draws of the null for T, n, q together (each field alone: 2/5 of them); with_power: the kappa
// resolution (two more solves).
Comparison compare_run(const Scene& scene, const Observed& obs, double wall_layer, int draws = 1000,
                       bool with_power = true);

}  // namespace granflux
