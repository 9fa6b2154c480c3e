// Closures ranked by how well they describe measured runs: the calibrated bulk chi^2/dof of T, n
// and q_x (compare.hpp) averaged over the runs, best first; closures without a solution rank last
// with the cause. The verdict combines the runs (independent): chi^2 and dof add, giving one
// p-value, and the kappa resolutions combine through their noncentralities (chi2_test.hpp). Its
// error: over K >= 2 runs the standard error of the mean of the runs' values (their scatter); for
// one run the spread of a noncentral chi^2 with nu points and noncentrality chi^2 - nu,
// sd(chi^2/nu) = sqrt(2 (2 chi^2 - nu)) / nu (Gaussian errors, the misfit taken as fixed): a lower
// bound, since a run also moves the theory it is compared with (measured family: the imposed
// values).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/choices.hpp"
#include "coupling/compare/chi2_result.hpp"

namespace granflux {

struct ClosureRank {
  std::string name, status;
  double chi2_dof_bulk = 0, worst_z_bulk = 0;
  double chi2_dof_bulk_err = 0;
  std::string error_from;             // "run-to-run scatter" or "noncentral chi2 (lower bound)"
  std::vector<double> chi2_dof_runs;  // per run, in the order given
  std::vector<double> p_value_runs, kappa_resolution_runs;
  double p_value = 1, kappa_resolution = -1;
  // chi2/dof with the estimated covariance, before calibration: the size of the misfit (the
  // calibrated value is bounded by what G groups can show), averaged over the runs.
  double chi2_raw_dof = 0;
  int dof = 0;
  std::string verdict;
  // The local EOS test (local_eos.hpp) combined over the runs the same way; the amplitude of the
  // collisional pressure, measured over the closure's, averaged with inverse-variance weights.
  std::string eos_from;
  Chi2Result eos;
  double eos_amplitude = 0, eos_amplitude_err = 0;
  std::string eos_verdict;
  std::string error;  // non-empty: no solution for some run
};

// The error of the mean chi^2/dof of `values` (one per run, `points` data points each, see above).
double chi2_dof_error(const std::vector<double>& values, int points);

// Every registered closure except `constant` (it needs fitted numbers, see `granflux fit`).
// boundary: the theory's boundary family (none: each run's own); measured ranks by the
// inner-interval test. groups: of the covariance (stripe_samples.hpp; 0 = its default). eos: a
// closure whose equation of state every closure uses (closure.eos; "" = each its own), so that the
// ranking is by transport alone. extra: closures ranked beside them (learnt:FILE, or a closure
// registered at run time); a learnt closure is judged only on runs it was not learnt from (an
// InputError names a run it was learnt from).
std::vector<ClosureRank> rank_closures(const std::vector<std::string>& runs, double wall_layer,
                                       std::optional<BoundaryFamily> boundary = {}, int groups = 0,
                                       const std::string& eos = "",
                                       const std::vector<std::string>& extra = {});

}  // namespace granflux
