// Global method: 3-stage Lobatto IIIA (Hermite-Simpson) collocation, 4th order, solved by KINSOL
// Newton with a banded exact Jacobian; the mesh is refined until the error estimate of T, n, q, P
// from three nested meshes (h, h/2, h/4, observed convergence order) is below the tolerance.
#pragma once
#include "continuum/solution.hpp"

namespace granflux {

// Uses tol, initial_intervals, max_intervals and max_newton of the options.
SolveReport solve_collocation(const EnergyBalance& model, const SolverSpec& opt, const Guess* warm);

}  // namespace granflux
