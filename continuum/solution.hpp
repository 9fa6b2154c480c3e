// Result of a continuum solve: profiles, pressure, error estimate and solver diagnostics.
#pragma once
#include <string>
#include <vector>

#include "continuum/energy_balance.hpp"
#include "continuum/solve_cause.hpp"

namespace granflux {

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

// Nodal values -> profiles, with a final admissibility check (phi below close packing,
// kappa_eff > 0, finite). Returns no failure or its cause.
SolveFailure fill_profiles(const EnergyBalance& model, const std::vector<double>& xi,
                           const std::vector<Vec4>& y, Profiles& out);
// Relative differences between two solutions on the same nodes.
ErrorEstimate compare_solutions(const EnergyBalance& model, const std::vector<Vec4>& a, const std::vector<Vec4>& b);

}  // namespace granflux
