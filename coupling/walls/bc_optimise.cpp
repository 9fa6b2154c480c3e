// Boundary-condition fit with GSL's nonlinear least squares (see bc_optimise.hpp).
#include "coupling/walls/bc_optimise.hpp"

#include <fmt/format.h>
#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "core/file_header.hpp"
#include "core/scene_edit.hpp"
#include "coupling/compare/theory_stripes.hpp"
#include "coupling/runs/run_setup.hpp"

namespace granflux {

namespace {

struct Problem {
  Scene base;
  const Observed* obs;
  BoundaryFamily family;
  bool shared;
  std::vector<int> stripes;  // bulk stripes used
  Guess warm;
  int solves = 0;
  std::string last_error;
  std::vector<std::string> names;
  std::vector<BcParameter> kinds;
  void add(BcParameter kind, const std::string& name, double start, std::vector<double>& u0) {
    kinds.push_back(kind), names.push_back(name), u0.push_back(start);
  }

  // The base scene with this family and the parameters u (positive ones as logarithms), as edits:
  // parameters outside the scene's ranges are refused like any scene value (InputError).
  Scene scene_for(const gsl_vector* u) const {
    std::vector<SceneEdit> e = {{"boundary.family", std::string(to_string(family)), ""}};
    auto val = [&](int i) { return std::exp(gsl_vector_get(u, i)); };
    const bool two =
        family == BoundaryFamily::TemperatureJump || family == BoundaryFamily::KnudsenLayer;
    const int per = two ? 2 : 1;
    for (int side = 0; side < 2; ++side) {
      const int o = shared ? 0 : side * per;
      const std::string s = side ? "right" : "left";
      if (family == BoundaryFamily::FluxEfficiency) e.push_back({"boundary.eta_" + s, val(o), ""});
      if (family == BoundaryFamily::Temperature) e.push_back({"boundary.T_" + s, val(o), ""});
      if (family == BoundaryFamily::TemperatureJump) {
        e.push_back({"boundary.T_" + s, val(o), ""});
        e.push_back({"boundary.jump_" + s, gsl_vector_get(u, o + 1), ""});  // linear: may reach 0
      }
      if (family == BoundaryFamily::KnudsenLayer) {
        e.push_back({"boundary.eta_" + s, val(o), ""});
        e.push_back({"boundary.layer_" + s, gsl_vector_get(u, o + 1), ""});  // linear: either sign
      }
    }
    return edited(base, e);
  }
  size_t residuals() const { return 3 * stripes.size(); }
};

int residual_fn(const gsl_vector* u, void* data, gsl_vector* f) {
  Problem& p = *static_cast<Problem*>(data);
  ++p.solves;
  try {
    const Scene s = p.scene_for(u);
    const TheoryStripes t = theory_on_stripes(s, p.obs->grid, p.warm.empty() ? nullptr : &p.warm);
    p.warm = t.guess;
    for (size_t i = 0; i < p.stripes.size(); ++i) {
      const int k = p.stripes[i];
      gsl_vector_set(f, 3 * i, (t.T[k] - p.obs->T[k]) / p.obs->T_err[k]);
      gsl_vector_set(f, 3 * i + 1, (t.n[k] - p.obs->n[k]) / p.obs->n_err[k]);
      gsl_vector_set(f, 3 * i + 2, (t.q[k] - p.obs->q[k]) / p.obs->q_err[k]);
    }
  } catch (const std::runtime_error& e) {  // ComputeError or InputError
    // No steady state for these parameters, or parameters outside the scene's ranges (a negative
    // jump): a large residual steers the trust region away.
    p.last_error = e.what();
    for (size_t i = 0; i < f->size; ++i) gsl_vector_set(f, i, 1e3);
  }
  return GSL_SUCCESS;
}

}  // namespace

std::vector<BoundaryFamily> fitted_families() {
  std::vector<BoundaryFamily> out;
  for (const auto& [family, name] : ChoiceNames<BoundaryFamily>::table)
    if (family != BoundaryFamily::ExactFlux && family != BoundaryFamily::Measured)
      out.push_back(family);
  return out;
}

std::vector<std::string> fitted_family_names() {
  std::vector<std::string> out;
  for (BoundaryFamily f : fitted_families()) out.emplace_back(to_string(f));
  return out;
}

std::vector<int> bulk_fit_stripes(const Observed& obs, double Lx, double bulk) {
  std::vector<int> out;
  for (int k = 0; k < obs.grid.size(); ++k)
    if (obs.f[k] >= 1 && std::abs(obs.grid.centre(k)) <= bulk * Lx / 2 && obs.T_err[k] > 0 &&
        obs.n_err[k] > 0 && obs.q_err[k] > 0)
      out.push_back(k);
  return out;
}

double bulk_residuals(BcFit& r, const Observed& obs, const std::vector<int>& stripes,
                      const Guess* warm) {
  const TheoryStripes t = theory_on_stripes(r.fitted, obs.grid, warm);
  double chi2 = 0;
  for (int k : stripes) {
    r.x.push_back(obs.grid.centre(k));
    r.residual_T.push_back((obs.T[k] - t.T[k]) / obs.T_err[k]);
    r.residual_n.push_back((obs.n[k] - t.n[k]) / obs.n_err[k]);
    r.residual_q.push_back((obs.q[k] - t.q[k]) / obs.q_err[k]);
    chi2 += std::pow(r.residual_T.back(), 2) + std::pow(r.residual_n.back(), 2) +
            std::pow(r.residual_q.back(), 2);
  }
  return chi2;
}

BcFit optimise_bc(const Scene& scene, const Observed& obs, BoundaryFamily family, double bulk,
                  bool per_wall) {
  if (family == BoundaryFamily::ExactFlux || family == BoundaryFamily::Measured)
    throw InputError(
        fmt::format("--family {}: not a fitted family, it has no parameters (allowed: {})",
                    to_string(family), fmt::join(fitted_family_names(), ", ")));
  if (!(bulk > 0 && bulk <= 1)) throw InputError(fmt::format("--bulk {}: must be in (0, 1]", bulk));
  if (obs.T.empty() || obs.n.empty() || obs.q.empty())
    throw InputError(
        "optimise-bc: the run must have measured T, n and q_x (observers T, q_kin, q_int)");
  const auto t0 = std::chrono::steady_clock::now();
  Problem p;
  p.base = scene;
  p.obs = &obs;
  p.family = family;
  p.shared = symmetric_driving(scene) && !per_wall;
  p.base.solver.tol =
      std::min(p.base.solver.tol, 1e-10);  // finite-difference Jacobians need a quiet residual
  p.stripes = bulk_fit_stripes(obs, scene.Lx, bulk);
  // Initial parameters: eta = 1, wall temperature from the outermost reachable stripes, jump length
  // 0.5.
  auto wall_T = [&](int side) {
    for (int i = 0; i < obs.grid.size(); ++i) {
      const int k = side ? obs.grid.size() - 1 - i : i;
      if (obs.f[k] >= 1) return obs.T[k];
    }
    return obs.T0;
  };
  std::vector<double> u0;
  for (int side = 0; side < (p.shared ? 1 : 2); ++side) {
    const std::string w = p.shared ? "" : (side ? "_right" : "_left");
    if (family == BoundaryFamily::FluxEfficiency)
      p.add(BcParameter::Efficiency, "eta" + w, 0.0, u0);
    if (family == BoundaryFamily::Temperature)
      p.add(BcParameter::WallTemperature, "T" + w, std::log(wall_T(side)), u0);
    if (family == BoundaryFamily::TemperatureJump) {
      p.add(BcParameter::WallTemperature, "T" + w, std::log(wall_T(side)), u0);
      p.add(BcParameter::JumpLength, "jump" + w, 0.5, u0);
    }
    if (family == BoundaryFamily::KnudsenLayer) {
      p.add(BcParameter::Efficiency, "eta" + w, 0.0, u0);
      p.add(BcParameter::WallLayer, "layer" + w, 0.0, u0);
    }
  }
  const size_t np = u0.size(), nr = p.residuals();
  if (nr <= np)
    throw InputError(fmt::format(
        "optimise-bc: {} data points in the bulk (--bulk {}) for {} parameters of '{}'; the "
        "family cannot be identified (widen --bulk or use narrower stripes)",
        nr, bulk, np, to_string(family)));
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residual_fn;
  fdf.df = nullptr;  // forward differences
  fdf.fvv = nullptr;
  fdf.n = nr;
  fdf.p = np;
  fdf.params = &p;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  params.h_df = 1e-5;
  gsl_multifit_nlinear_workspace* work =
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, nr, np);
  gsl_vector* u = gsl_vector_alloc(np);
  for (size_t i = 0; i < np; ++i) gsl_vector_set(u, i, u0[i]);
  gsl_multifit_nlinear_init(u, &fdf, work);
  int info = 0;
  const int status =
      gsl_multifit_nlinear_driver(100, 1e-8, 1e-8, 1e-10, nullptr, nullptr, &info, work);
  BcFit r;
  r.family = family;
  r.names = p.names;
  r.kinds = p.kinds;
  r.iterations = static_cast<int>(gsl_multifit_nlinear_niter(work));
  const gsl_vector* best = gsl_multifit_nlinear_position(work);
  const gsl_matrix* J = gsl_multifit_nlinear_jac(work);
  const gsl_vector* f = gsl_multifit_nlinear_residual(work);
  gsl_matrix* cov = gsl_matrix_alloc(np, np);
  double chi2 = 0;
  gsl_blas_ddot(f, f, &chi2);
  // Identifiability: a parameter that does not move the profiles leaves a zero Jacobian column.
  std::string unidentified;
  for (size_t j = 0; j < np; ++j) {
    double norm = 0;
    for (size_t i = 0; i < nr; ++i) norm += std::pow(gsl_matrix_get(J, i, j), 2);
    if (std::sqrt(norm) < 1e-6) unidentified = p.names[j];
  }
  gsl_multifit_nlinear_covar(J, 1e-12, cov);
  auto linear = [&](size_t i) { return fitted_linearly(p.kinds[i]); };
  for (size_t i = 0; i < np; ++i) {
    const double u = gsl_vector_get(best, i),
                 su = std::sqrt(std::max(gsl_matrix_get(cov, i, i), 0.0));
    r.values.push_back(linear(i) ? u : std::exp(u));
    r.errors.push_back(linear(i) ? su : std::exp(u) * su);
  }
  r.fitted = p.scene_for(best);
  gsl_matrix_free(cov);
  gsl_vector_free(u);
  const bool failed_solve = chi2 >= 1e6 * static_cast<double>(nr) * 0.999;
  gsl_multifit_nlinear_free(work);
  if (status != GSL_SUCCESS && status != GSL_EMAXITER && status != GSL_ENOPROG)
    throw ComputeError(
        fmt::format("optimise-bc: the least-squares driver stopped: {}", gsl_strerror(status)));
  if (failed_solve)
    throw ComputeError(
        fmt::format("optimise-bc: no steady state anywhere along the fit ({})", p.last_error));
  if (!unidentified.empty())
    throw InputError(fmt::format(
        "optimise-bc: family '{}' cannot be identified from the data: parameter {} does not "
        "change the bulk profiles",
        to_string(family), unidentified));
  for (size_t j = 0; j < np; ++j)
    if (!std::isfinite(r.errors[j]) ||
        r.errors[j] > 10.0 * std::max(std::abs(r.values[j]), linear(j) ? 0.1 : 0.0))
      throw InputError(fmt::format(
          "optimise-bc: family '{}' cannot be identified from the data: {} is undetermined "
          "({:.4g} ± {:.3g})",
          to_string(family), p.names[j], r.values[j], r.errors[j]));
  r.points = static_cast<int>(nr);
  r.chi2_dof = chi2 / static_cast<double>(nr - np);
  r.solves = p.solves;
  bulk_residuals(r, obs, p.stripes, &p.warm);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

ResultRecord BcFit::record() const {
  ResultRecord r;
  r.add("family", std::string(to_string(family)), "", "boundary family");
  for (size_t i = 0; i < names.size(); ++i) {
    r.add(fmt::format("parameters.{}.value", names[i]), values[i], "", names[i]).in_h5 = false;
    r.add(fmt::format("parameters.{}.error", names[i]), errors[i], "", "  error").in_h5 = false;
  }
  r.add("chi2_dof", chi2_dof, "1", "chi2/dof");
  r.add("points", static_cast<long>(points), "", "points");
  r.add("solves", static_cast<long>(solves), "", "solves");
  r.add("iterations", static_cast<long>(iterations), "", "iterations");
  r.add("seconds", seconds, "s", "time");
  return r;
}

void BcFit::save(const std::string& path) const {
  H5File h(path, H5File::Mode::Create);
  write_scene_and_program(h, fitted);
  h.write("/bc/x", x, "a", "bulk stripe centres");
  h.write("/bc/residual_T", residual_T, "1", "(measured - theory)/error");
  h.write("/bc/residual_n", residual_n, "1", "(measured - theory)/error");
  h.write("/bc/residual_q", residual_q, "1", "(measured - theory)/error");
  h.write("/bc/values", values);
  h.write("/bc/errors", errors);
  h.attr("/bc", "parameters", fmt::format("{}", fmt::join(names, ", ")));
  record().write_attributes(h, "/bc");
  h.commit();
}

}  // namespace granflux
