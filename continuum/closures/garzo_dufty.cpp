// Garzo & Dufty, Enskog first Sonine approximation in d = 2 (docs/design.md §6): kappa*, mu*, zeta*
// with a2(alpha). Every coefficient is derived from the collision integrals and tested
// (test_enskog_derivation).
#include "continuum/closure_registry.hpp"
#include "continuum/enskog_sonine.hpp"

namespace granflux {
namespace {

class GarzoDufty : public GenericClosure<GarzoDufty> {
 public:
  explicit GarzoDufty(const ClosureParams& p)
      : GenericClosure(p, p.alpha), a2_(sonine_a2(p.alpha, 2)) {}
  std::string name() const override { return "garzo-dufty"; }
  std::string status() const override {
    return "kappa, mu, zeta, a2, p: derived from the Enskog collision integrals and tested "
           "(d = 2, 3; the published 3D form at d = 3)";
  }

  template <class S>
  Transport<S> compute(const S& n, const S& T) const {
    S phi = area_fraction(1.0) * n;
    auto red = enskog_sonine<S>(2, phi, params().chi, alpha(), a2_, true);
    S k0 = kappa0<S>(T);
    Transport<S> t;
    t.kappa_kinetic = k0 * red.kappa_k;
    t.kappa_collisional = k0 * (red.kappa - red.kappa_k);
    t.mu = T * k0 / n * red.mu;
    t.zeta = zeta_from_reduced<S>(red.zeta_star, n, T);
    return t;
  }

 private:
  double a2_;
};

}  // namespace

std::unique_ptr<Closure> make_garzo_dufty(const ClosureParams& p) {
  return std::make_unique<GarzoDufty>(p);
}
ClosureInfo info_garzo_dufty() {
  return {"garzo-dufty", "derived and tested",
          "Garzo-Dufty Enskog theory, first Sonine approximation, d = 2, with a2(alpha)"};
}

}  // namespace granflux
