// The paper's local test of a closure (its text around Fig. 3): kappa and mu evaluated at the
// measured n(x), T(x), with the measured gradients, predict q_x = -kappa dT/dx - mu dn/dx stripe by
// stripe, to be set against the measured q_x. Gradients as the fit takes them (transport_fit.hpp);
// the prediction's error from the gradients' errors, sigma^2 = kappa^2 sigma_T'^2 + mu^2
// sigma_n'^2.
#pragma once
#include <string>
#include <vector>

#include "core/result_record.hpp"
#include "coupling/runs/run_data.hpp"

namespace granflux {

struct LocalFluxRegion {
  std::string region;  // whole | inner (|x| < Lx/4) | outer
  int points = 0;
  double chi2_dof = 0;
  double ratio = 0, ratio_err = 0;  // sum q_pred / sum q over the region, with its error
};

struct LocalFluxTest {
  std::string closure, status;
  std::vector<double> x, q, q_err, predicted, predicted_err, kappa_loc, mu_loc, z;
  std::vector<LocalFluxRegion> regions;
  void add_to(ResultRecord& r) const;  // as "local.<region>.*"
};

// The scene's closure at the run's measured fields. Throws InputError without T, n and q_x.
LocalFluxTest local_flux_test(const Scene& scene, const Observed& obs);

}  // namespace granflux
