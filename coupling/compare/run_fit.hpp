// The fit of a run as `granflux fit` reports it: kappa and mu per region (transport_fit.hpp),
// kappa0 and mu0 of every closure at phi0 and the measured T0, the checks of one closure, and its
// /fit file.
#pragma once
#include <string>
#include <vector>

#include "coupling/compare/transport_fit.hpp"

namespace granflux {

// `granflux fit RUN`: the fits of every region, the closures for comparison, and the constant
// closure that feeds the whole-box fit back.
struct RunFit {
  std::string run;
  Scene scene;
  int groups = 16;
  double epsilon = 0, phi0 = 0, T0 = 0;
  std::vector<double> x;  // stripe centres
  std::vector<TransportFit> fits;
  std::vector<ClosureAtMeasured> closures;
  // closure.name = "constant" with the whole-box kappa and mu and this base (its zeta and EOS).
  double feed_back_kappa = 0, feed_back_mu = 0;
  std::string feed_back_base;
  std::string feed_back;  // the front end's command that uses them ("" = not reported)
  // Filled by check_closure: the closure of the checks, one ClosureCheck per fit, kappa_eff.
  std::string checked_closure, check_status, check_warning;  // warning: the closure's solve failed
  std::vector<ClosureCheck> checks;
  EffectiveConductivity kappa_eff;
  ResultRecord record() const;               // `fit --json`
  void save(const std::string& path) const;  // /fit
};
// Throws InputError for groups outside [4, 1024]. The closure checks use `closure` (empty: the run
// scene's); a closure solution that does not converge leaves checks empty and says why in
// check_warning.
RunFit fit_run(const RunData& run, int groups, const std::string& closure = "");
// The closure checks of fit_run.
void check_closure(RunFit& r, const RunData& run, const std::string& closure);

}  // namespace granflux
