// Stripe-by-stripe comparison with calibrated chi^2 tests (see compare.hpp).
#include "coupling/compare/compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "continuum/closure.hpp"
#include "core/error.hpp"
#include "coupling/compare/chi2_test.hpp"

namespace granflux {

std::vector<bool> bulk_stripes(const StripeGrid& g, double Lx, double wall_layer) {
  std::vector<bool> b;
  for (int k = 0; k < g.size(); ++k)
    b.push_back(g.edge(k) >= -Lx / 2 + wall_layer - 1e-12 &&
                g.edge(k + 1) <= Lx / 2 - wall_layer + 1e-12);
  return b;
}

std::string Comparison::verdict() const { return granflux::verdict(bulk_test); }

namespace {
constexpr double kKappaStep = 0.02;  // relative kappa step of the resolution's derivative

const std::vector<double>& theory_field(const TheoryStripes& t, size_t f) {
  const std::vector<double>* v[] = {&t.T, &t.n, &t.q, &t.zeta, &t.p};
  return *v[f];
}

// The measured components (field, stripe) laid out one field after another; -1: field not measured.
struct Layout {
  std::array<int, kStripeFields.size()> offset{};
  int size = 0, stripes = 0;
  explicit Layout(const Observed& o) : stripes(o.grid.size()) {
    for (size_t f = 0; f < kStripeFields.size(); ++f)
      offset[f] = o.field(f).empty() ? -1 : std::exchange(size, size + stripes);
  }
};

struct Component {
  size_t f;
  int k;
};

// Everything a test over a set of components needs that does not change with the set.
struct TestInputs {
  const Observed& obs;
  const Layout& lay;
  const TheoryStripes& theory;
  bool measured_family;
  const MeasuredBoundary& imposed;
  const std::vector<TheoryStripes>& shifted;  // measured family: at +1 sigma of each imposed value
  const std::vector<TheoryStripes>& kappa;    // at kappa_scale 1 + step, 1 - step (may be empty)
  Eigen::MatrixXd Y;                          // pseudo-values (G x M)
  Eigen::VectorXd sigma;
};

// level_only: the set's mean residual alone (p_xx, flat by the momentum balance: its stripes hold
// one number). power: along the kappa-scaled theory (the resolution is stated for T, n and q in the
// bulk together).
Chi2Result run_test(const TestInputs& in, const std::vector<Component>& set, std::uint64_t seed,
                    int draws, bool level_only, bool power) {
  Chi2Problem pr;
  const Eigen::Index p = static_cast<Eigen::Index>(set.size());
  pr.r.resize(p);
  pr.P = Eigen::MatrixXd::Zero(p, in.lay.size);
  const double errors[3] = {in.imposed.T_left_err, in.imposed.T_right_err, in.imposed.disks_err};
  for (Eigen::Index i = 0; i < p; ++i) {
    const auto [f, k] = set[i];
    pr.r(i) = in.obs.field(f)[k] - theory_field(in.theory, f)[k];
    pr.P(i, in.lay.offset[f] + k) = 1.0;
    if (!in.measured_family) continue;
    for (int j = 0; j < 3; ++j) {
      const double J =
          (theory_field(in.shifted[j], f)[k] - theory_field(in.theory, f)[k]) / errors[j];
      for (int s = 0; s < in.lay.stripes; ++s) {
        pr.P(i, in.lay.offset[0] + s) -= J * in.imposed.dT[j][s];
        pr.P(i, in.lay.offset[1] + s) -= J * in.imposed.dn[j][s];
      }
    }
  }
  if (!in.measured_family) {
    // With every occupied stripe in the set, the n residuals sum to N - N exactly: one constraint.
    std::vector<Eigen::Index> rows;
    for (Eigen::Index i = 0; i < p; ++i)
      if (set[i].f == 1) rows.push_back(i);
    int occupied = 0;
    for (double v : in.obs.n) occupied += v > 0;
    if (!rows.empty() && static_cast<int>(rows.size()) == occupied) {
      Eigen::VectorXd u = Eigen::VectorXd::Zero(p);
      for (Eigen::Index i : rows) u(i) = 1.0 / std::sqrt(static_cast<double>(rows.size()));
      pr.P -= u * (u.transpose() * pr.P);
      pr.r -= u * u.dot(pr.r);
    }
  }
  pr.Y = in.Y, pr.sigma = in.sigma;
  if (power && !in.kappa.empty()) {
    pr.direction.resize(p);
    for (Eigen::Index i = 0; i < p; ++i) {
      const auto [f, k] = set[i];
      pr.direction(i) =
          -(theory_field(in.kappa[0], f)[k] - theory_field(in.kappa[1], f)[k]) / (2 * kKappaStep);
    }
  }
  if (level_only && p > 0) {
    const Eigen::RowVectorXd mean = Eigen::RowVectorXd::Constant(p, 1.0 / static_cast<double>(p));
    pr.P = mean * pr.P, pr.r = mean * pr.r;
    if (pr.direction.size()) pr.direction = mean * pr.direction;
  }
  return chi2_test(pr, draws, seed);
}
}  // namespace

Comparison compare_run(const Scene& scene, const Observed& obs, double wall_layer, int draws,
                       bool with_power) {
  Comparison c;
  c.closure = scene.closure.name;
  c.family = to_string(scene.bc.family);
  c.measured_family = scene.bc.family == BoundaryFamily::Measured;
  Scene theory_scene = scene;
  if (c.measured_family) {
    c.imposed = measured_boundary(scene, obs);
    theory_scene = edited(scene, c.imposed.edits());
  }
  const SteadySolution sol = SteadySolution::solve(theory_scene);
  c.closure_status = sol.closure().status();
  c.closure_eos = sol.closure().eos_from();
  c.theory = theory_on_stripes(sol, obs.grid);
  for (int k = 0; k < obs.grid.size(); ++k) c.x.push_back(obs.grid.centre(k));
  if (c.measured_family) {
    c.bulk.assign(obs.grid.size(), false);
    for (int k = c.imposed.first; k < c.imposed.last; ++k) c.bulk[k] = true;
  } else {
    c.bulk = bulk_stripes(obs.grid, scene.Lx, wall_layer);
  }
  if (!(wall_layer >= 0) || std::find(c.bulk.begin(), c.bulk.end(), true) == c.bulk.end())
    throw InputError(fmt::format(
        "--wall-layer {}: no stripe of the box (Lx = {:.4g}) is left in the bulk (allowed: 0 "
        "to {:.4g})",
        wall_layer, scene.Lx, scene.Lx / 2 - obs.grid.width()));
  // The imposed values' errors: one solve per value at +1 sigma (the theory is smooth in them).
  std::vector<TheoryStripes> shifted, kappa;
  if (c.measured_family)
    for (int which = 0; which < 3; ++which)
      shifted.push_back(theory_on_stripes(edited(scene, c.imposed.edits_shifted(which)), obs.grid,
                                          &c.theory.guess));
  if (with_power)
    for (double s : {1 + kKappaStep, 1 - kKappaStep}) {
      std::vector<SceneEdit> e = c.measured_family ? c.imposed.edits() : std::vector<SceneEdit>{};
      e.push_back({"closure.kappa_scale", s * scene.closure.kappa_scale, ""});
      kappa.push_back(theory_on_stripes(edited(scene, e), obs.grid, &c.theory.guess));
    }

  const Layout lay(obs);
  TestInputs in{obs, lay, c.theory, c.measured_family, c.imposed, shifted, kappa, {}, {}};
  in.sigma.resize(lay.size);
  if (obs.samples.groups > 0) in.Y.resize(obs.samples.groups, lay.size);
  for (size_t f = 0; f < kStripeFields.size(); ++f) {
    if (lay.offset[f] < 0) continue;
    for (int k = 0; k < lay.stripes; ++k) {
      in.sigma(lay.offset[f] + k) = obs.field_err(f)[k];
      for (int g = 0; g < obs.samples.groups; ++g)
        in.Y(g, lay.offset[f] + k) = obs.samples.field[f][g][k];
    }
  }
  std::vector<Component> joint_all, joint_bulk;
  std::uint64_t seed = 1;
  for (size_t f = 0; f < kStripeFields.size(); ++f) {
    if (lay.offset[f] < 0) continue;
    const std::vector<double>&m = obs.field(f), &e = obs.field_err(f),
          &t = theory_field(c.theory, f);
    FieldComparison fc{kStripeFields[f], m, e, t, {}, 0, 0, 0, 0, 0, {}, {}, {}, 0};
    if (c.measured_family) {
      fc.theory_error.assign(m.size(), 0.0);
      for (const auto& s : shifted)
        for (size_t k = 0; k < m.size(); ++k)
          fc.theory_error[k] += std::pow(theory_field(s, f)[k] - t[k], 2);
      for (double& v : fc.theory_error) v = std::sqrt(v);
    }
    std::vector<Component> all, bulk;
    double share = 0;
    for (int k = 0; k < lay.stripes; ++k) {
      const bool counted = obs.f[k] > 0 && e[k] > 0 && (!c.measured_family || c.bulk[k]);
      if (!counted) {  // unreachable stripe, an exact value, or outside the measured family's
                       // interval
        fc.z.push_back(0.0);
        continue;
      }
      const double st = c.measured_family ? fc.theory_error[k] : 0.0, var = e[k] * e[k] + st * st;
      const double z = (m[k] - t[k]) / std::sqrt(var);
      fc.z.push_back(z);
      share += st * st / var;
      all.push_back({f, k});
      if (c.bulk[k])
        bulk.push_back({f, k}), fc.worst_z_bulk = std::max(fc.worst_z_bulk, std::abs(z));
    }
    fc.points_all = static_cast<int>(all.size()), fc.points_bulk = static_cast<int>(bulk.size());
    fc.theory_error_share = all.empty() ? 0 : share / static_cast<double>(all.size());
    const bool level = kStripeFields[f] == std::string("p_xx");
    fc.all = run_test(in, all, seed++, 2 * draws / 5, level, false);
    fc.bulk_test = run_test(in, bulk, seed++, 2 * draws / 5, level, false);
    fc.chi2_dof_all = fc.all.chi2_dof(), fc.chi2_dof_bulk = fc.bulk_test.chi2_dof();
    if (f < 3) {
      joint_all.insert(joint_all.end(), all.begin(), all.end());
      joint_bulk.insert(joint_bulk.end(), bulk.begin(), bulk.end());
      c.worst_z_bulk = std::max(c.worst_z_bulk, fc.worst_z_bulk);
    }
    c.fields.push_back(std::move(fc));
  }
  c.all = run_test(in, joint_all, seed++, draws, false, false);
  c.bulk_test = run_test(in, joint_bulk, seed++, draws, false, true);
  c.chi2_dof_all = c.all.chi2_dof(), c.chi2_dof_bulk = c.bulk_test.chi2_dof();
  c.points_bulk = static_cast<int>(joint_bulk.size());
  // The share of chi^2 outside the bulk, from the diagonal z (a description, not a test).
  double z_all = 0, z_bulk = 0;
  for (const auto& f : c.fields)
    if (f.name == "T" || f.name == "n" || f.name == "q_x")
      for (size_t k = 0; k < f.z.size(); ++k)
        z_all += f.z[k] * f.z[k], z_bulk += c.bulk[k] ? f.z[k] * f.z[k] : 0;
  c.wall_layer_share = z_all > 0 ? (z_all - z_bulk) / z_all : 0;
  c.T0_measured = obs.T0, c.T0_measured_err = obs.T0_err, c.T0_theory = c.theory.T0;
  if (c.measured_family) {  // the density-weighted T of the inner stripes, like the theory's T0
                            // there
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
