// The equation of state tested apart from transport: the measured p_xx/(n T) of each bulk stripe
// against the closure's p*(phi) at the stripe's measured phi = pi n/4 (p = n T p*, docs/design.md
// §4). The residuals r_k = p_k/(n_k T_k) - p*(phi_k) are linear in (T, n, p_xx) to first order
// (delta method), so their pseudo-values follow from the stripes' jackknife pseudo-values and the
// calibrated test of chi2_test.hpp applies to them; its resolution is stated in the collisional
// part, p* - 1 -> (1 + s)(p* - 1). Needs no solve: it holds whatever the transport coefficients
// are.
#pragma once
#include <string>
#include <vector>

#include "core/result_record.hpp"
#include "coupling/compare/chi2_result.hpp"
#include "coupling/runs/run_data.hpp"

namespace granflux {

struct LocalEosTest {
  std::string closure, eos_from;  // eos_from: the closure whose p* was tested (closure.eos)
  // per scored stripe: p_xx/(n T), p* (of phi; for a closure given as functions p(n, T)/(n T)) and
  // the error of the residual p_xx/(n T) - p*
  std::vector<double> x, phi, ratio, pstar, residual_err;
  Chi2Result test;
  // The measured collisional pressure over the closure's, (p_xx/(n T) - 1)/(p* - 1), fitted as one
  // amplitude with the full covariance (generalised least squares), and its error.
  double amplitude = 0, amplitude_err = 0;
  std::string verdict() const { return granflux::verdict(test, "p* - 1"); }
  void add_to(ResultRecord& r) const;  // as "eos.*"
};

// The scene's closure (with closure.eos applied) against the run's stripes at least `wall_layer`
// from both walls. Throws InputError without measured T, n and p_xx.
LocalEosTest local_eos_test(const Scene& scene, const Observed& obs, double wall_layer,
                            int draws = 1000);

}  // namespace granflux
