// Continuum theory averaged over the measurement's stripes, like with like: the centre density and
// the fluxes are stripe averages (zero where centres cannot be), the temperature is density-weighted,
// and p_xx carries the stripe's reachable fraction, as the measured values do.
#pragma once
#include <vector>

#include "continuum/steady_solver.hpp"
#include "core/scene.hpp"
#include "particles/stripe_grid.hpp"

namespace granflux {

struct TheoryStripes {
  std::vector<double> T, n, q, zeta, p;
  double P = 0, T0 = 0;  // pressure, and the mean temperature sum m v^2/2 / N
  SolveReport report;
};

// Throws ComputeError with the solver's named cause when the scene has no steady state.
TheoryStripes theory_on_stripes(const Scene& scene, const StripeGrid& g, const SolveOptions& opt);
// The density-weighted mean temperature of a solved scene.
double theory_mean_temperature(const Scene& scene, const SolveReport& rep);

}  // namespace granflux
