// Elastic Enskog reference: kappa/kappa0 = 1/chi + 3 phi + (9/4 + 4/pi) phi^2 chi, p* at alpha = 1,
// mu = 0. zeta is the first order in eps = 1 - alpha^2 of the Enskog loss, -sqrt(pi) eps chi n^2
// T^{3/2} (zero at alpha = 1), so that the paper's elastic scaling limit (v_drive = eps) stays well
// posed.
#include "continuum/closure_registry.hpp"
#include "continuum/enskog_sonine.hpp"

namespace granflux {
namespace {

class ElasticEnskog : public GenericClosure<ElasticEnskog> {
 public:
  explicit ElasticEnskog(const ClosureParams& p) : GenericClosure(p, 1.0) {}
  std::string name() const override { return "elastic-enskog"; }
  std::string status() const override {
    return "kappa, p: elastic Enskog (garzo-dufty at alpha = 1, derived and tested); mu = 0; "
           "zeta: first order in eps";
  }

  template <class S>
  Transport<S> compute(const S& n, const S& T) const {
    S phi = area_fraction(1.0) * n;
    auto red = enskog_sonine<S>(2, phi, params().chi, 1.0, 0.0, true);
    S k0 = kappa0<S>(T);
    const double eps = 1.0 - alpha() * alpha();
    Transport<S> t;
    t.kappa_kinetic = k0 * red.kappa_k;
    t.kappa_collisional = k0 * (red.kappa - red.kappa_k);
    t.mu = S(0.0);
    const S zs = S(0.5 * eps) * chi<S>(params().chi, phi);
    t.zeta = zeta_from_reduced<S>(zs, n, T);
    return t;
  }
};

}  // namespace

std::unique_ptr<Closure> make_elastic_enskog(const ClosureParams& p) {
  return std::make_unique<ElasticEnskog>(p);
}
ClosureInfo info_elastic_enskog() {
  return {"elastic-enskog", "reference (alpha = 1 transport)",
          "Elastic Enskog kappa and equation of state, mu = 0, zeta to first order in eps"};
}

}  // namespace granflux
