// Nodal solver states -> the profiles of a SolveReport (solve_report.hpp), and two solutions
// compared.
#pragma once
#include <string>
#include <vector>

#include "continuum/energy_balance.hpp"
#include "continuum/solve_report.hpp"

namespace granflux {

// Nodal values -> profiles, with a final admissibility check (phi below close packing,
// kappa_eff > 0, finite). Returns no failure or its cause.
SolveFailure fill_profiles(const EnergyBalance& model, const std::vector<double>& xi,
                           const std::vector<Vec4>& y, Profiles& out);
// Relative differences between two solutions on the same nodes.
ErrorEstimate compare_solutions(const EnergyBalance& model, const std::vector<Vec4>& a,
                                const std::vector<Vec4>& b);

}  // namespace granflux
