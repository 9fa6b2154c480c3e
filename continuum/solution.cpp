// Turning nodal states into physical profiles and comparing two solutions.
#include "continuum/solution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/units.hpp"

namespace granflux {

double ErrorEstimate::max() const { return std::max({T, n, q, P}); }

namespace {
SolveFailure collect_profiles(const EnergyBalance& model, const std::vector<double>& xi,
                              const std::vector<Vec4>& y, Profiles& p) {
  model.prefetch(y, false);
  for (size_t i = 0; i < xi.size(); ++i) {
    LocalFields f = model.fields(xi[i], y[i]);
    const double vals[] = {f.T, f.n, f.q, f.kappa, f.mu, f.zeta, f.kappa_eff, f.P};
    for (double v : vals)
      if (!std::isfinite(v))
        return {SolveCause::NonFinite,
                fmt::format("non-finite field at x = {:.4g} (T = {:.4g})", f.x, f.T)};
    if (f.phi >= kClosePacking)
      return {SolveCause::ClosePacking, fmt::format("phi = {:.4f} >= close packing {:.4f} at x = "
                                                    "{:.4g}: the closure's density is unphysical",
                                                    f.phi, kClosePacking, f.x)};
    if (!(f.kappa_eff > 0.0))
      return {
          SolveCause::IllPosedFlux,
          fmt::format("kappa_eff = {:.4g} <= 0 at x = {:.4g}: the heat-flux law is ill-posed there",
                      f.kappa_eff, f.x)};
    p.x.push_back(f.x);
    p.T.push_back(f.T);
    p.n.push_back(f.n);
    p.phi.push_back(f.phi);
    p.q.push_back(f.q);
    p.kappa.push_back(f.kappa);
    p.kappa_kinetic.push_back(f.kappa_kinetic);
    p.kappa_collisional.push_back(f.kappa_collisional);
    p.mu.push_back(f.mu);
    p.zeta.push_back(f.zeta);
    p.kappa_eff.push_back(f.kappa_eff);
  }
  return {};
}
}  // namespace

SolveFailure fill_profiles(const EnergyBalance& model, const std::vector<double>& xi,
                           const std::vector<Vec4>& y, Profiles& p) {
  p = Profiles{};
  SolveFailure bad = collect_profiles(model, xi, y, p);
  if (bad.failed()) p = Profiles{};
  return bad;
}

ErrorEstimate compare_solutions(const EnergyBalance& model, const std::vector<Vec4>& a,
                                const std::vector<Vec4>& b) {
  ErrorEstimate e;
  double qmax = 0.0;
  for (const auto& v : b) qmax = std::max(qmax, std::abs(v[1]));
  if (qmax == 0.0) qmax = 1.0;
  for (size_t i = 0; i < a.size(); ++i) {
    e.T = std::max(e.T, std::abs(std::expm1(a[i][0] - b[i][0])));
    e.q = std::max(e.q, std::abs(a[i][1] - b[i][1]) / qmax);
    e.P = std::max(e.P, std::abs(a[i][3] - b[i][3]) / std::abs(b[i][3]));
    const double na = model.density(a[i]), nb = model.density(b[i]);
    if (std::isfinite(na) && std::isfinite(nb)) e.n = std::max(e.n, std::abs(na - nb) / nb);
  }
  return e;
}

}  // namespace granflux
