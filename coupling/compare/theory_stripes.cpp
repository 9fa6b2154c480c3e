// Stripe averages of a continuum solution from its integrals (see theory_stripes.hpp).
#include "coupling/compare/theory_stripes.hpp"

namespace granflux {

TheoryStripes theory_on_stripes(const SteadySolution& sol, const StripeGrid& g) {
  TheoryStripes t;
  t.P = sol.pressure();
  t.guess = sol.guess();
  const double w = g.width();
  FieldIntegrals total;
  for (int k = 0; k < g.size(); ++k) {
    const FieldIntegrals s = sol.integrate(g.edge(k), g.edge(k + 1));
    t.n.push_back(s.n / w);
    t.T.push_back(s.n > 0 ? s.nT / s.n : 0.0);
    t.q.push_back(s.q / w);
    t.zeta.push_back(s.zeta / w);
    t.p.push_back(t.P * s.length / w);
    total.n += s.n, total.nT += s.nT;
  }
  t.T0 = total.nT / total.n;
  return t;
}

TheoryStripes theory_on_stripes(const Scene& scene, const StripeGrid& g, const Guess* warm) {
  return theory_on_stripes(SteadySolution::solve(scene, warm), g);
}

}  // namespace granflux
