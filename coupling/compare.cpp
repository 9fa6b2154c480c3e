// Stripe-by-stripe comparison (see compare.hpp).
#include "coupling/compare.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"


namespace granflux {

std::vector<bool> bulk_stripes(const StripeGrid& g, double Lx, double wall_layer) {
  std::vector<bool> b;
  for (int k = 0; k < g.size(); ++k)
    b.push_back(g.edge(k) >= -Lx / 2 + wall_layer - 1e-12 && g.edge(k + 1) <= Lx / 2 - wall_layer + 1e-12);
  return b;
}

Comparison compare_run(const Scene& scene, const Observed& obs, double wall_layer) {
  Comparison c;
  c.closure = scene.closure.name;
  const SteadySolution sol = SteadySolution::solve(scene);
  c.closure_status = sol.closure().status();
  c.theory = theory_on_stripes(sol, obs.grid);
  for (int k = 0; k < obs.grid.size(); ++k) c.x.push_back(obs.grid.centre(k));
  c.bulk = bulk_stripes(obs.grid, scene.Lx, wall_layer);
  if (!(wall_layer >= 0) || std::find(c.bulk.begin(), c.bulk.end(), true) == c.bulk.end())
    throw InputError(fmt::format("--wall-layer {}: no stripe of the box (Lx = {:.4g}) is left in the bulk (allowed: 0 "
                                 "to {:.4g})",
                                 wall_layer, scene.Lx, scene.Lx / 2 - obs.grid.width()));
  double chi_all = 0, chi_bulk = 0;
  int n_all = 0, n_bulk = 0;
  auto add = [&](const char* name, const std::vector<double>& m, const std::vector<double>& e,
                 const std::vector<double>& t, bool in_total) {
    if (m.empty()) return;
    FieldComparison f{name, m, e, t, {}, 0, 0, 0, 0, 0};
    double sa = 0, sb = 0;
    for (size_t k = 0; k < m.size(); ++k) {
      if (obs.f[k] <= 0 || !(e[k] > 0)) {  // unreachable stripe or an exact value: not a data point
        f.z.push_back(0.0);
        continue;
      }
      const double z = (m[k] - t[k]) / e[k];
      f.z.push_back(z);
      sa += z * z, ++f.points_all;
      if (c.bulk[k]) sb += z * z, ++f.points_bulk, f.worst_z_bulk = std::max(f.worst_z_bulk, std::abs(z));
    }
    f.chi2_dof_all = f.points_all ? sa / f.points_all : 0;
    f.chi2_dof_bulk = f.points_bulk ? sb / f.points_bulk : 0;
    if (in_total) {
      chi_all += sa, chi_bulk += sb, n_all += f.points_all, n_bulk += f.points_bulk;
      c.worst_z_bulk = std::max(c.worst_z_bulk, f.worst_z_bulk);
    }
    c.fields.push_back(std::move(f));
  };
  add("T", obs.T, obs.T_err, c.theory.T, true);
  add("n", obs.n, obs.n_err, c.theory.n, true);
  add("q_x", obs.q, obs.q_err, c.theory.q, true);
  add("zeta", obs.zeta, obs.zeta_err, c.theory.zeta, false);
  add("p_xx", obs.p, obs.p_err, c.theory.p, false);
  c.chi2_dof_all = n_all ? chi_all / n_all : 0;
  c.chi2_dof_bulk = n_bulk ? chi_bulk / n_bulk : 0;
  c.T0_measured = obs.T0, c.T0_measured_err = obs.T0_err, c.T0_theory = c.theory.T0;
  c.P_measured = obs.P, c.P_measured_err = obs.P_err, c.P_theory = c.theory.P;
  return c;
}

}  // namespace granflux
