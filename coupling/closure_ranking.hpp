// Closures ranked by how well they describe measured runs: the bulk chi^2/dof of T, n and q_x
// (compare.hpp) averaged over the runs, best first; closures without a solution rank last with the cause.
// Its error: over K >= 2 runs the standard error of the mean of the runs' values (their scatter); for one
// run the spread of a noncentral chi^2 with nu points and noncentrality chi^2 - nu,
// sd(chi^2/nu) = sqrt(2 (2 chi^2 - nu)) / nu (Gaussian errors, the misfit taken as fixed): a lower bound,
// since a run also moves the theory it is compared with (measured family: the imposed values).
#pragma once
#include <string>
#include <vector>

namespace granflux {

struct ClosureRank {
  std::string name, status;
  double chi2_dof_bulk = 0, worst_z_bulk = 0;
  double chi2_dof_bulk_err = 0;
  std::string error_from;             // "run-to-run scatter" or "noncentral chi2 (lower bound)"
  std::vector<double> chi2_dof_runs;  // per run, in the order given
  std::string error;  // non-empty: no solution for some run
};

// The error of the mean chi^2/dof of `values` (one per run, `points` data points each, see above).
double chi2_dof_error(const std::vector<double>& values, int points);

// Every registered closure except `constant` (it needs fitted numbers, see `granflux fit`). boundary: the
// theory's boundary family ("" = each run's own); "measured" ranks by the inner-interval test.
std::vector<ClosureRank> rank_closures(const std::vector<std::string>& runs, double wall_layer,
                                       const std::string& boundary = "");

}  // namespace granflux
