// Every wall family side by side on one run (docs/design.md §5): exact-flux as it is, each fitted
// family through optimise_bc, then for each the bulk chi^2/dof of the fit, chi^2/dof over the whole
// box and the share of the chi^2 of T, n, q_x within `wall_layer` diameters of the walls
// (compare.hpp). The best family is the lowest Akaike value chi^2 + 2k over the fit's points, k its
// number of parameters.
#pragma once
#include <string>
#include <vector>

#include "coupling/walls/bc_optimise.hpp"

namespace granflux {

struct FamilyFit {
  BcFit fit;                // parameters empty for exact-flux
  double chi2_dof_all = 0;  // T, n, q_x over every stripe (compare_run at the fitted scene)
  double wall_layer_share = 0;
  double aic = 0;     // chi^2 + 2k on the fit's points
  std::string error;  // non-empty: the family could not be fitted (cause)
};

struct FamilyComparison {
  std::vector<FamilyFit> families;  // exact-flux, then fitted_families() in order
  std::string best;                 // lowest aic among those fitted
  double bulk = 0, wall_layer = 0;
  ResultRecord record() const;               // `optimise-bc --family all --json`
  void save(const std::string& path) const;  // /bc/<family> per family, the best family's scene
};

FamilyComparison compare_families(const Scene& scene, const Observed& obs, double bulk,
                                  bool per_wall, double wall_layer);

}  // namespace granflux
