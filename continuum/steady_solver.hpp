// Entry point of the continuum part: builds closure and BVP for a scene, solves it with the chosen
// method and, if a direct solve fails, by warm-started continuation: in alpha (from the warm start
// or from near-elastic), then in the line density lambda (from a dilute system).
#pragma once
#include <memory>

#include "continuum/closure.hpp"
#include "continuum/solution.hpp"

namespace granflux {

struct SolveOptions {
  std::string method = "global";
  double tol = 1e-8;
  int initial_intervals = 16;
  int max_intervals = 40000;
  int max_newton = 60;
  int segments = 0;
  bool continuation = true;
  const Guess* warm = nullptr;  // previous solution to start from
  bool density_continuation_started = false;  // internal: no nested continuation in lambda
};

SolveOptions options_from(const Scene& scene);

// Never throws for a physically impossible scene: the report carries converged = false and the cause.
// Throws InputError only for scenes the continuum problem does not accept (periodic walls, bad closure).
SolveReport solve_steady(const Scene& scene, const SolveOptions& opt);

// The same scene with a new alpha; walls whose v_drive follows eps follow the new eps.
Scene with_alpha(const Scene& scene, double alpha);

}  // namespace granflux
