// The local flux test (see local_flux.hpp).
#include "coupling/compare/local_flux.hpp"

#include <fmt/format.h>

#include <cmath>

#include "continuum/closure_registry.hpp"
#include "coupling/compare/transport_fit.hpp"

namespace granflux {

LocalFluxTest local_flux_test(const Scene& scene, const Observed& obs) {
  const GradientData g = gradients(obs);
  const auto closure = make_closure(scene);
  LocalFluxTest t;
  t.closure = closure->name();
  t.status = closure->status();
  for (size_t i = 0; i < g.x.size(); ++i) {
    const int k = static_cast<int>(std::floor((g.x[i] - obs.grid.edge(0)) / obs.grid.width()));
    const auto tr = closure->transport(obs.n[k], obs.T[k]);
    const double kappa = tr.kappa(), mu = tr.mu;
    const double pred = -kappa * g.dT[i] - mu * g.dn[i];
    const double err = std::hypot(kappa * g.dT_err[i], mu * g.dn_err[i]);
    t.x.push_back(g.x[i]), t.q.push_back(g.q[i]), t.q_err.push_back(g.q_err[i]);
    t.predicted.push_back(pred), t.predicted_err.push_back(err);
    t.kappa_loc.push_back(kappa), t.mu_loc.push_back(mu);
    t.z.push_back((g.q[i] - pred) / std::hypot(g.q_err[i], err));
  }
  for (const char* name : {"whole", "inner", "outer"}) {
    const std::string region = name;
    LocalFluxRegion r{region, 0, 0, 0, 0};
    double chi = 0, sq = 0, sp = 0, vq = 0, vp = 0;
    for (size_t i = 0; i < t.x.size(); ++i) {
      const bool inner = std::abs(t.x[i]) < scene.Lx / 4;
      if (region != "whole" && inner != (region == "inner")) continue;
      // q is odd in x under symmetric driving: sum |q| with the sign of each half.
      const double s = t.x[i] < 0 ? 1.0 : -1.0;
      chi += t.z[i] * t.z[i], ++r.points;
      sq += s * t.q[i], sp += s * t.predicted[i];
      vq += t.q_err[i] * t.q_err[i], vp += t.predicted_err[i] * t.predicted_err[i];
    }
    if (r.points > 0 && sq != 0) {
      r.chi2_dof = chi / r.points;
      r.ratio = sp / sq;
      r.ratio_err = std::abs(r.ratio) * std::sqrt(vp / (sp * sp) + vq / (sq * sq));
    }
    t.regions.push_back(r);
  }
  return t;
}

void LocalFluxTest::add_to(ResultRecord& rec) const {
  for (const auto& r : regions) {
    const std::string g = "local." + r.region + ".";
    rec.add(g + "points", static_cast<long>(r.points), "", "local test, " + r.region + ": stripes")
        .in_h5 = false;
    rec.add(g + "chi2_dof", r.chi2_dof, "1", "local test, " + r.region + ": chi2/dof of q_x")
        .in_h5 = false;
    rec.add(g + "ratio", r.ratio, "1", "local test, " + r.region + ": predicted / measured q_x")
        .in_h5 = false;
    rec.add(g + "ratio_error", r.ratio_err, "1", "its error").in_h5 = false;
  }
}

}  // namespace granflux
