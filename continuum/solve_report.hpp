// Result of a continuum solve: profiles, pressure, error estimate and solver diagnostics, the local
// fields at one point, and the guess that warm-starts a neighbouring solve. Plain data, no Eigen.
#pragma once
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "continuum/solve_cause.hpp"
#include "core/choices.hpp"

namespace granflux {

struct LocalFields {
  double x, T, n, phi, q, P, kappa, kappa_kinetic, kappa_collisional, mu, zeta, kappa_eff;
};

// A solution sampled on xi in physical units (ln T, q, m/lambda, P): the currency of warm starts
// between problems whose scalings differ (continuation, method cross-checks).
struct Guess {
  std::vector<double> xi;
  std::vector<std::array<double, 4>> phys;
  double alpha = std::nan("");  // the restitution it was solved at (continuation starts there)
  bool empty() const { return xi.empty(); }
};

struct Profiles {
  std::vector<double> x, T, n, phi, q, kappa, kappa_kinetic, kappa_collisional, mu, zeta, kappa_eff;
};

struct ErrorEstimate {
  double T = 0, n = 0, q = 0, P = 0;  // relative (q relative to max |q|)
  double max() const;
};

struct SolveReport {
  bool converged = false;
  std::string error;  // the named cause when not converged
  SolveCause cause = SolveCause::None;
  SolverMethod method = SolverMethod::Global;
  double pressure = 0.0;
  Profiles profiles;
  ErrorEstimate error_estimate;
  int newton_iterations = 0;
  int intervals = 0;  // global method: final mesh
  int segments = 0;   // shooting: segments used
  int refinements = 0;
  int continuation_steps = 0;
  double solver_seconds = 0.0;
  Guess guess;  // the solution, for warm starts
};

}  // namespace granflux
