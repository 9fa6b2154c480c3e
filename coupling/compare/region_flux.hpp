// The heat flux towards the centre averaged over one fixed x-range and its mirror,
//   q_R = (1/|R|) sum over the stripes k in R = [a, b] and [-b, -a] of sign(-x_k) q_x(k),
// with the ends of R on stripe edges, so that runs of different stripe widths average over exactly
// the same region (docs/design.md §3, "Stripe width"). Error: jackknife over groups of blocks.
#pragma once
#include <vector>

#include "coupling/runs/run_data.hpp"

namespace granflux {

// The stripes of `grid` that make up [a, b] (0 <= a < b <= Lx/2) and [-b, -a]. Throws InputError
// naming the end that is not a stripe edge (to 1e-9 a).
std::vector<int> region_stripes(const StripeGrid& grid, double a, double b);

struct RegionFlux {
  double a = 0, b = 0;  // the region: [a, b] and [-b, -a]
  int stripes = 0;
  double value = 0, error = 0;
  int groups = 0;  // jackknife groups of blocks
};
// Needs the measured q_x (observers q_kin, q_int) and walls. groups: 4 to the run's blocks.
RegionFlux region_flux(const RunData& run, double a, double b, int groups = 16);

}  // namespace granflux
