// Second, independent method: multiple shooting. CVODE (Adams) integrates the BVP and its
// variational equations Phi' = (df/dy) Phi over K segments; KINSOL Newton solves the wall and
// continuity conditions (banded). The error estimate compares solves at two CVODE tolerances.
#pragma once
#include "continuum/solution.hpp"

namespace granflux {

// Uses tol, segments (0: automatic, from 16 doubled on failure) and max_newton of the options.
SolveReport solve_shooting(const EnergyBalance& model, const SolverSpec& opt, const Guess* warm);

}  // namespace granflux
