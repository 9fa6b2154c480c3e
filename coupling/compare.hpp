// Theory against measurement, stripe by stripe: residuals z = (measured - theory)/error, and
// chi^2/dof over the whole box and over the bulk (stripes at least `wall_layer` from both walls).
#pragma once
#include <string>
#include <vector>

#include "coupling/measured_boundary.hpp"
#include "coupling/run_file.hpp"
#include "coupling/theory_stripes.hpp"

namespace granflux {

struct FieldComparison {
  std::string name;
  std::vector<double> measured, error, theory, z;
  double chi2_dof_all = 0, chi2_dof_bulk = 0, worst_z_bulk = 0;
  int points_all = 0, points_bulk = 0;
  std::vector<double> theory_error;  // measured family: the imposed values' errors propagated (else empty)
  double theory_error_share = 0;     // mean over the points of sigma_theory^2 / (sigma^2 + sigma_theory^2)
};

struct Comparison {
  std::string closure, closure_status;
  std::vector<double> x;
  std::vector<bool> bulk;
  std::vector<FieldComparison> fields;  // T, n, q, zeta, p_xx where measured
  double chi2_dof_all = 0, chi2_dof_bulk = 0, worst_z_bulk = 0;  // T, n and q together
  int points_bulk = 0;                                            // of T, n and q together
  double wall_layer_share = 0;  // of the total chi^2 of T, n, q: the part in the stripes outside the bulk
  double T0_measured = 0, T0_measured_err = 0, T0_theory = 0;
  double P_measured = 0, P_measured_err = 0, P_theory = 0, P_theory_err = 0;
  std::string family;               // the boundary family of the theory
  bool measured_family = false;     // then: theory on [x_left, x_right] from the run's values there
  MeasuredBoundary imposed;
  TheoryStripes theory;
  ResultRecord record() const;  // the entry of `compare --json`
  void write(H5File& f) const;  // /compare/<closure>
};
// The file of `granflux compare`: the run's scene, /compare/<closure> per comparison, and attributes.
void save_comparisons(const std::string& path, const Scene& scene, const std::string& run_path, double wall_layer,
                      const std::vector<Comparison>& comparisons);

std::vector<bool> bulk_stripes(const StripeGrid& g, double Lx, double wall_layer);
// With boundary.family = measured the theory is solved on the inner interval with the run's T at its
// ends and its disks in between (measured_boundary.hpp); only the stripes in between are compared, and
// the imposed values' errors, propagated by re-solving at +1 sigma each, enter every z.
Comparison compare_run(const Scene& scene, const Observed& obs, double wall_layer);

}  // namespace granflux
