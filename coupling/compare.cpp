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

namespace {
// Each theory field per stripe, by name.
const std::vector<double>& theory_field(const TheoryStripes& t, const std::string& name) {
  if (name == "T") return t.T;
  if (name == "n") return t.n;
  if (name == "q_x") return t.q;
  if (name == "zeta") return t.zeta;
  return t.p;
}
}  // namespace

Comparison compare_run(const Scene& scene, const Observed& obs, double wall_layer) {
  Comparison c;
  c.closure = scene.closure.name;
  c.family = to_string(scene.bc.family);
  c.measured_family = scene.bc.family == BoundaryFamily::Measured;
  Scene theory_scene = scene;
  if (c.measured_family) {
    c.imposed = measured_boundary(scene, obs);
    theory_scene = with_overrides(scene, c.imposed.overrides());
  }
  const SteadySolution sol = SteadySolution::solve(theory_scene);
  c.closure_status = sol.closure().status();
  c.theory = theory_on_stripes(sol, obs.grid);
  for (int k = 0; k < obs.grid.size(); ++k) c.x.push_back(obs.grid.centre(k));
  if (c.measured_family) {
    c.bulk.assign(obs.grid.size(), false);
    for (int k = c.imposed.first; k < c.imposed.last; ++k) c.bulk[k] = true;
  } else {
    c.bulk = bulk_stripes(obs.grid, scene.Lx, wall_layer);
  }
  if (!(wall_layer >= 0) || std::find(c.bulk.begin(), c.bulk.end(), true) == c.bulk.end())
    throw InputError(fmt::format("--wall-layer {}: no stripe of the box (Lx = {:.4g}) is left in the bulk (allowed: 0 "
                                 "to {:.4g})",
                                 wall_layer, scene.Lx, scene.Lx / 2 - obs.grid.width()));
  // The imposed values' errors: one solve per value at +1 sigma (the theory is smooth in them).
  std::vector<TheoryStripes> shifted;
  if (c.measured_family)
    for (int which = 0; which < 3; ++which)
      shifted.push_back(theory_on_stripes(with_overrides(scene, c.imposed.overrides_shifted(which)), obs.grid,
                                          &c.theory.guess));
  double chi_all = 0, chi_bulk = 0;
  int n_all = 0, n_bulk = 0;
  auto add = [&](const char* name, const std::vector<double>& m, const std::vector<double>& e,
                 const std::vector<double>& t, bool in_total) {
    if (m.empty()) return;
    FieldComparison f{name, m, e, t, {}, 0, 0, 0, 0, 0, {}, 0};
    if (c.measured_family) {
      f.theory_error.assign(m.size(), 0.0);
      for (const auto& s : shifted)
        for (size_t k = 0; k < m.size(); ++k) f.theory_error[k] += std::pow(theory_field(s, name)[k] - t[k], 2);
      for (double& v : f.theory_error) v = std::sqrt(v);
    }
    double sa = 0, sb = 0, share = 0;
    for (size_t k = 0; k < m.size(); ++k) {
      const bool counted = obs.f[k] > 0 && e[k] > 0 && (!c.measured_family || c.bulk[k]);
      if (!counted) {  // unreachable stripe, an exact value, or outside the measured family's interval
        f.z.push_back(0.0);
        continue;
      }
      const double st = c.measured_family ? f.theory_error[k] : 0.0, var = e[k] * e[k] + st * st;
      const double z = (m[k] - t[k]) / std::sqrt(var);
      f.z.push_back(z);
      sa += z * z, ++f.points_all, share += st * st / var;
      if (c.bulk[k]) sb += z * z, ++f.points_bulk, f.worst_z_bulk = std::max(f.worst_z_bulk, std::abs(z));
    }
    f.chi2_dof_all = f.points_all ? sa / f.points_all : 0;
    f.chi2_dof_bulk = f.points_bulk ? sb / f.points_bulk : 0;
    f.theory_error_share = f.points_all ? share / f.points_all : 0;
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
  c.wall_layer_share = chi_all > 0 ? (chi_all - chi_bulk) / chi_all : 0;
  c.chi2_dof_all = n_all ? chi_all / n_all : 0;
  c.chi2_dof_bulk = n_bulk ? chi_bulk / n_bulk : 0;
  c.points_bulk = static_cast<int>(n_bulk);
  c.T0_measured = obs.T0, c.T0_measured_err = obs.T0_err, c.T0_theory = c.theory.T0;
  if (c.measured_family) {  // the density-weighted T of the inner stripes, like the theory's T0 there
    double nT = 0, n = 0, var = 0;
    for (int k = c.imposed.first; k < c.imposed.last; ++k)
      nT += obs.n[k] * obs.T[k], n += obs.n[k], var += std::pow(obs.n[k] * obs.T_err[k], 2);
    c.T0_measured = nT / n, c.T0_measured_err = std::sqrt(var) / n;
  }
  c.P_measured = obs.P, c.P_measured_err = obs.P_err, c.P_theory = c.theory.P;
  for (const auto& s : shifted) c.P_theory_err += std::pow(s.P - c.theory.P, 2);
  c.P_theory_err = std::sqrt(c.P_theory_err);
  return c;
}

}  // namespace granflux
