// Continuum theory averaged over the measurement's stripes, like with like: the centre density and
// the fluxes are stripe averages (zero where centres cannot be), the temperature is
// density-weighted, and p_xx carries the stripe's reachable fraction, as the measured values do.
#pragma once
#include <vector>

#include "continuum/steady_solution.hpp"
#include "core/scene.hpp"
#include "particles/stripe_grid.hpp"

namespace granflux {

struct TheoryStripes {
  std::vector<double> T, n, q, zeta, p;
  double P = 0, T0 = 0;  // pressure, and the mean temperature sum m v^2/2 / N
  Guess guess;           // the solution, for warm starts of a neighbouring solve
};

// Throws ComputeError with the solver's named cause when the solution has not converged.
TheoryStripes theory_on_stripes(const SteadySolution& solution, const StripeGrid& g);
// Solves the scene (from `warm` if given) and averages it over the stripes.
TheoryStripes theory_on_stripes(const Scene& scene, const StripeGrid& g,
                                const Guess* warm = nullptr);

}  // namespace granflux
