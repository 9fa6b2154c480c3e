// KINSOL Newton with line search on a banded system F(u) = 0 with a user Jacobian; shared by the
// collocation and the multiple-shooting solvers.
#pragma once
#include <sundials/sundials_types.h>

#include <functional>
#include <string>
#include <vector>

namespace granflux {

struct BandedSystem {
  int size = 0, upper = 0, lower = 0;
  // Residual: returns 0 on success, > 0 if the point is inadmissible (recoverable), < 0 fatal.
  std::function<int(const double* u, double* F)> residual;
  // Jacobian at the last residual point: calls set(i, j, value) for every non-zero entry.
  std::function<int(const double* u, const std::function<void(int, int, double)>& set)> jacobian;
};

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  double fnorm = 0.0;
  std::string flag;
};

NewtonResult solve_banded(const BandedSystem& sys, std::vector<double>& u, double ftol, int max_iters);

}  // namespace granflux
