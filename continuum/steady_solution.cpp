// SteadySolution: evaluation and integrals on the cubic Hermite interpolant of the solved states.
#include "continuum/steady_solution.hpp"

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
constexpr double kWeight[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};
}  // namespace

SteadySolution SteadySolution::solve(const Scene& scene, const Guess* warm) {
  return SteadySolution(scene, solve_steady(scene, warm));
}

SteadySolution::SteadySolution(const Scene& scene, SolveReport report)
    : scene_(scene), closure_(make_closure(scene)), report_(std::move(report)) {
  if (!report_.converged) return;
  balance_ = std::make_shared<const EnergyBalance>(scene_, *closure_);
  diagnostics_ = diagnose(scene_, *balance_, report_);
}

const EnergyBalance& SteadySolution::balance() const {
  if (!balance_)
    throw ComputeError(fmt::format("theory ({}): {}", scene_.closure.name, report_.error));
  return *balance_;
}

std::vector<LocalFields> SteadySolution::at(const std::vector<double>& x) const {
  const EnergyBalance& m = balance();
  std::vector<double> xi;
  for (double v : x) xi.push_back(std::clamp((v - m.x_of(0.0)) / m.length(), 0.0, 1.0));
  const std::vector<Vec4> y = m.from_guess(report_.guess, xi);
  std::vector<LocalFields> out;
  m.prefetch(y, false);
  for (size_t k = 0; k < xi.size(); ++k) out.push_back(m.fields(xi[k], y[k]));
  return out;
}

LocalFields SteadySolution::at(double x) const { return at(std::vector<double>{x})[0]; }

FieldIntegrals SteadySolution::integrate(double a, double b) const {
  FieldIntegrals r;
  const EnergyBalance& m = balance();  // its interval: the box, or the measured family's inner one
  a = std::max(a, m.x_of(0.0)), b = std::min(b, m.x_of(1.0));
  if (b <= a) return r;
  r.length = b - a;
  const int pieces = std::max(1, static_cast<int>(std::ceil((b - a) / 0.25)));
  std::vector<double> x, w;
  for (int p = 0; p < pieces; ++p) {
    const double lo = a + (b - a) * p / pieces, hi = a + (b - a) * (p + 1) / pieces;
    for (int k = 0; k < 5; ++k) {
      x.push_back(0.5 * (lo + hi) + 0.5 * (hi - lo) * kNode[k]);
      w.push_back(0.5 * (hi - lo) * kWeight[k]);
    }
  }
  const std::vector<LocalFields> f = at(x);
  for (size_t k = 0; k < x.size(); ++k) {
    if (!std::isfinite(f[k].n) || !std::isfinite(f[k].zeta))
      throw ComputeError(
          fmt::format("theory: the solution is not admissible at x = {:.4g}", f[k].x));
    r.n += w[k] * f[k].n, r.nT += w[k] * f[k].n * f[k].T, r.q += w[k] * f[k].q,
        r.zeta += w[k] * f[k].zeta;
  }
  return r;
}

double SteadySolution::mean_temperature() const {
  const FieldIntegrals s = integrate(balance().x_of(0.0), balance().x_of(1.0));
  return s.nT / s.n;
}

}  // namespace granflux
