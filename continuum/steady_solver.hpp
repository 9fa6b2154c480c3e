// Entry point of the continuum part: builds closure and BVP for a scene, solves it with the chosen
// method and, if a direct solve fails, by warm-started continuation: in alpha (from the warm start
// or from near-elastic), then in the line density lambda (from a dilute system).
#pragma once
#include <memory>

#include "continuum/solve_report.hpp"
#include "core/scene.hpp"

namespace granflux {

// Solves with the scene's own options (scene.solver), from `warm` if given (a neighbouring
// solution). Never throws for a physically impossible scene: the report carries converged = false
// and the cause. Throws InputError only for scenes the continuum problem does not accept (periodic
// walls, bad closure). SteadySolution (steady_solution.hpp) is the result to read fields from.
SolveReport solve_steady(const Scene& scene, const Guess* warm = nullptr);

// The same scene with a new alpha; walls whose v_drive follows eps follow the new eps.
Scene with_alpha(const Scene& scene, double alpha);

}  // namespace granflux
