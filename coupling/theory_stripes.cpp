// Stripe averages of a continuum solution by Gauss-Legendre quadrature on the cubic Hermite
// interpolant of the solution (see theory_stripes.hpp).
#include "coupling/theory_stripes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "continuum/closure_registry.hpp"
#include "continuum/energy_balance.hpp"
#include "core/error.hpp"

namespace granflux {

namespace {
// 5-point Gauss-Legendre on [-1, 1].
constexpr double kNode[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                             0.9061798459386640};
constexpr double kWeight[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                               0.2369268850561891};

struct Integrals {
  double n = 0, nT = 0, q = 0, zeta = 0, length = 0;
};

// Integrals of n, nT, q, zeta over [a, b] (inside the centres' range), in pieces of at most 0.25.
Integrals integrate(const EnergyBalance& model, const Guess& guess, double a, double b) {
  Integrals r;
  if (b <= a) return r;
  r.length = b - a;
  const int pieces = std::max(1, static_cast<int>(std::ceil((b - a) / 0.25)));
  std::vector<double> xi, w;
  for (int p = 0; p < pieces; ++p) {
    const double lo = a + (b - a) * p / pieces, hi = a + (b - a) * (p + 1) / pieces;
    for (int k = 0; k < 5; ++k) {
      const double x = 0.5 * (lo + hi) + 0.5 * (hi - lo) * kNode[k];
      xi.push_back(std::clamp((x - model.x_of(0.0)) / model.length(), 0.0, 1.0));
      w.push_back(0.5 * (hi - lo) * kWeight[k]);
    }
  }
  const std::vector<Vec4> y = model.from_guess(guess, xi);
  for (size_t k = 0; k < xi.size(); ++k) {
    const LocalFields f = model.fields(xi[k], y[k]);
    if (!std::isfinite(f.n) || !std::isfinite(f.zeta))
      throw ComputeError(fmt::format("theory: the solution is not admissible at x = {:.4g}", f.x));
    r.n += w[k] * f.n, r.nT += w[k] * f.n * f.T, r.q += w[k] * f.q, r.zeta += w[k] * f.zeta;
  }
  return r;
}
}  // namespace

TheoryStripes theory_on_stripes(const Scene& scene, const StripeGrid& g, const SolveOptions& opt) {
  TheoryStripes t;
  t.report = solve_steady(scene, opt);
  if (!t.report.converged) throw ComputeError(fmt::format("theory ({}): {}", scene.closure.name, t.report.error));
  auto closure = make_closure(scene);
  const EnergyBalance model(scene, *closure);
  t.P = t.report.pressure;
  const double xl = scene.x_left(), xr = scene.x_right(), w = g.width();
  Integrals total;
  for (int k = 0; k < g.size(); ++k) {
    const Integrals s = integrate(model, t.report.guess, std::max(g.edge(k), xl), std::min(g.edge(k + 1), xr));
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

double theory_mean_temperature(const Scene& scene, const SolveReport& rep) {
  auto closure = make_closure(scene);
  const EnergyBalance model(scene, *closure);
  const Integrals s = integrate(model, rep.guess, scene.x_left(), scene.x_right());
  return s.nT / s.n;
}

}  // namespace granflux
