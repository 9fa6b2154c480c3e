// Second, independent method: multiple shooting. CVODE (Adams) integrates the BVP and its
// variational equations Phi' = (df/dy) Phi over K segments; KINSOL Newton solves the wall and
// continuity conditions (banded). The error estimate compares solves at two CVODE tolerances.
#pragma once
#include "continuum/solution.hpp"

namespace granflux {

struct ShootingOptions {
  double tol = 1e-8;
  int segments = 0;  // 0: automatic (start at 4, double on failure)
  int max_newton = 60;
  int output_points = 201;
};

SolveReport solve_shooting(const EnergyBalance& model, const ShootingOptions& opt, const Guess* warm);

}  // namespace granflux
