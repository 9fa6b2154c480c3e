// Jenkins & Richman (1985) as printed in the paper: kappa of Eq. (8), zeta = -16 eps phi^2 chi
// (T/pi)^{3/2}. mu is RECONSTRUCTED (docs/design.md §6): the Garzo-Dufty mu with a2 = 0 and zeta*
// out of the denominators, whose constants are derived from the Enskog collision integrals and
// tested (test_enskog_derivation).
#include "continuum/closure_registry.hpp"
#include "continuum/enskog_sonine.hpp"

namespace granflux {
namespace {

class JenkinsRichman : public GenericClosure<JenkinsRichman> {
 public:
  explicit JenkinsRichman(const ClosureParams& p) : GenericClosure(p, p.alpha) {}
  std::string name() const override { return "jenkins-richman"; }
  std::string status() const override {
    return "kappa, zeta: paper Eq. (8) as printed; mu: reconstructed (Garzo-Dufty with a2 = 0, no "
           "zeta* in denominators; its constants derived and tested)";
  }

  template <class S>
  Transport<S> compute(const S& n, const S& T) const {
    using std::sqrt;
    const double a = alpha(), r = (1.0 + a) / 2.0, eps = 1.0 - a * a;
    const ChiKind kind = params().chi;
    S phi = area_fraction(1.0) * n;
    S c = chi<S>(kind, phi);
    S st = sqrt(T / kPi);
    S kin_reduced = (2.0 + 3.0 * phi * c * r * r * (4.0 * r - 3.0)) / (r * c * (17.0 - 15.0 * r));
    S kappa_total = (kin_reduced * (2.0 + 3.0 * phi * c * r) + 8.0 * phi * phi * c * r / kPi) * st;
    Transport<S> t;
    t.kappa_kinetic = 2.0 * kin_reduced * st;  // kappa0 kappa_k,JR*
    t.kappa_collisional = kappa_total - t.kappa_kinetic;
    t.zeta = -16.0 * eps * phi * phi * c * st * st * st;
    auto red = enskog_sonine<S>(2, phi, kind, a, 0.0, false);
    t.mu = T * kappa0<S>(T) / n * red.mu;
    return t;
  }
};

}  // namespace

std::unique_ptr<Closure> make_jenkins_richman(const ClosureParams& p) {
  return std::make_unique<JenkinsRichman>(p);
}
ClosureInfo info_jenkins_richman() {
  return {"jenkins-richman", "paper (kappa, zeta); reconstructed (mu)",
          "Jenkins & Richman: the paper's kappa (Eq. 8) and zeta; mu reconstructed"};
}

}  // namespace granflux
