// fit_run, its record and its /fit file (see run_fit.hpp).
#include "coupling/compare/run_fit.hpp"

#include <fmt/format.h>

#include <cmath>

#include "continuum/closure_registry.hpp"
#include "core/error.hpp"
#include "core/file_header.hpp"
#include "core/scene_edit.hpp"
#include "core/units.hpp"
#include "particles/measurement.hpp"

namespace granflux {

void check_closure(RunFit& r, const RunData& run, const std::string& closure) {
  const Scene scene =
      closure.empty() ? run.scene : theory_scene(run, {{"closure.name", closure, ""}});
  const auto cl = make_closure(scene);
  r.checked_closure = cl->name(), r.check_status = cl->status();
  const Observed obs = observed_from(run.profiles);
  const GradientData g = gradients(obs);
  r.kappa_eff = effective_conductivity(g, closure_at_points(*cl, obs, g));
  r.checks = closure_checks(scene, obs, r.check_warning);
  // The amplitudes' jackknife errors over groups of the run's blocks (the same weights, as for
  // kappa, mu).
  const size_t nb = run.measurement->blocks().blocks();
  const int groups = static_cast<int>(std::min<size_t>(r.groups, nb));
  if (groups < 4) return;
  std::vector<std::vector<double>> a(r.checks.size()), b(r.checks.size());
  for (int j = 0; j < groups; ++j) {
    const Observed oj = observed_without_group(run, j, groups);
    GradientData gj = gradients(oj);
    gj.q_err = g.q_err, gj.dT_err = g.dT_err, gj.dn_err = g.dn_err;
    gj.T_err_stripes = g.T_err_stripes, gj.n_err_stripes = g.n_err_stripes;
    const ClosurePoints cj = closure_at_points(*cl, oj, gj);
    for (size_t i = 0; i < r.checks.size(); ++i) {
      const AmplitudeFit f = fit_amplitudes(gj, cj, r.checks[i].region, scene.Lx);
      a[i].push_back(f.A), b[i].push_back(f.B);
    }
  }
  for (size_t i = 0; i < r.checks.size(); ++i) {
    r.checks[i].amplitude.A_jk_err = jackknife_error(a[i]);
    if (r.checks[i].amplitude.B_defined) r.checks[i].amplitude.B_jk_err = jackknife_error(b[i]);
  }
}

RunFit fit_run(const RunData& run, int groups, const std::string& closure) {
  if (groups < 4 || groups > 1024)
    throw InputError(fmt::format("--groups {}: allowed 4 to 1024", groups));
  RunFit r;
  r.run = run.path, r.scene = run.scene, r.groups = groups;
  const Observed obs = observed_from(run.profiles);
  r.epsilon = run.scene.epsilon(), r.phi0 = run.scene.phi0(), r.T0 = obs.T0;
  for (const auto& region : fit_regions()) r.fits.push_back(fit_transport(run, region, groups));
  for (int k = 0; k < obs.grid.size(); ++k) r.x.push_back(obs.grid.centre(k));
  const double n0 = 4.0 * r.phi0 / kPi;
  for (const auto& info : registered_closures()) {
    if (info.name == "constant") continue;
    const auto closure = make_closure(edited(run.scene, "closure.name", info.name));
    ClosureAtMeasured c{info.name, closure->status(), {}, {}, 0, 0};
    for (int k = 0; k < obs.grid.size(); ++k) {
      const bool ok = obs.f[k] >= 1 && obs.n[k] > 0;
      const auto t = ok ? closure->transport(obs.n[k], obs.T[k]) : Transport<double>{0, 0, 0, 0};
      c.kappa_loc.push_back(t.kappa()), c.mu_loc.push_back(t.mu);
    }
    const auto t0 = closure->transport(n0, obs.T0);
    c.kappa0 = t0.kappa(), c.mu0 = t0.mu;
    r.closures.push_back(std::move(c));
  }
  const TransportFit& whole = r.fits[0];
  r.feed_back_kappa = whole.kappa, r.feed_back_mu = whole.mu;
  r.feed_back_base =
      run.scene.closure.name == "constant" ? run.scene.closure.base : run.scene.closure.name;
  check_closure(r, run, closure);
  return r;
}

ResultRecord RunFit::record() const {
  ResultRecord r;
  // Only finite numbers reach JSON and HDF5 (a singular amplitude fit leaves its keys out).
  auto num = [&r](const std::string& name, double v, const std::string& units = "") {
    if (std::isfinite(v)) r.add(name, v, units);
  };
  r.add("heat_flux_convention", std::string("q = -kappa dT/dx - mu dn/dx"));
  for (size_t i = 0; i < fits.size(); ++i) {
    const TransportFit& f = fits[i];
    const std::string g = fmt::format("fits.{}.", f.region);
    r.add(fmt::format("{}kappa", g), f.kappa, "m v0 / a");
    r.add(fmt::format("{}kappa_error", g), f.kappa_err, "m v0 / a");
    r.add(fmt::format("{}kappa_error_jackknife", g), f.kappa_jk_err, "m v0 / a");
    r.add(fmt::format("{}mu", g), f.mu, "m v0^3 a");
    r.add(fmt::format("{}mu_error", g), f.mu_err, "m v0^3 a");
    r.add(fmt::format("{}mu_error_jackknife", g), f.mu_jk_err, "m v0^3 a");
    r.add(fmt::format("{}mu_over_eps", g), epsilon > 0 ? f.mu / epsilon : 0.0);
    r.add(fmt::format("{}mu_identifiable", g), f.mu_identifiable());
    r.add(fmt::format("{}covariance", g), f.covariance);
    r.add(fmt::format("{}correlation", g), f.correlation);
    r.add(fmt::format("{}condition", g), f.condition);
    r.add(fmt::format("{}chi2_dof", g), f.chi2_dof);
    r.add(fmt::format("{}points", g), static_cast<long>(f.points));
    r.add(fmt::format("{}ill_conditioned", g), f.ill_conditioned);
    if (i >= checks.size()) continue;
    const ClosureCheck& c = checks[i];
    if (c.solved) {
      num(g + "kappa_closure_mean", c.kappa_closure, "m v0 / a");
      num(g + "mu_closure_mean", c.mu_closure, "m v0^3 a");
      num(g + "kappa_on_closure_profile", c.kappa_fit, "m v0 / a");
      num(g + "mu_on_closure_profile", c.mu_fit, "m v0^3 a");
      num(g + "kappa_bias", c.kappa_bias(), "m v0 / a");
      num(g + "mu_bias", c.mu_bias(), "m v0^3 a");
      if (c.kappa_closure != 0)
        num(g + "kappa_bias_relative", c.kappa_bias() / std::abs(c.kappa_closure));
      if (c.mu_closure != 0) num(g + "mu_bias_relative", c.mu_bias() / std::abs(c.mu_closure));
    }
    const AmplitudeFit& a = c.amplitude;
    num(g + "amplitude_A", a.A), num(g + "amplitude_A_error", a.A_err);
    num(g + "amplitude_A_error_jackknife", a.A_jk_err);
    r.add(g + "amplitude_B_defined", a.B_defined);
    if (a.B_defined) {
      num(g + "amplitude_B", a.B), num(g + "amplitude_B_error", a.B_err);
      num(g + "amplitude_B_error_jackknife", a.B_jk_err);
      num(g + "amplitude_covariance", a.covariance),
          num(g + "amplitude_correlation", a.correlation);
    }
    num(g + "amplitude_chi2_dof", a.chi2_dof);
    if (c.solved) {
      num(g + "amplitude_A_bias", c.amplitude_closure.A - 1);
      if (c.amplitude_closure.B_defined) num(g + "amplitude_B_bias", c.amplitude_closure.B - 1);
    }
  }
  for (const auto& c : closures) {
    r.add(fmt::format("closures.{}.kappa0", c.name), c.kappa0, "m v0 / a");
    r.add(fmt::format("closures.{}.mu0", c.name), c.mu0, "m v0^3 a");
    r.add(fmt::format("closures.{}.status", c.name), c.status);
  }
  if (!checked_closure.empty()) {
    r.add("check.closure", checked_closure).h5_name = "check_closure";
    r.add("check.status", check_status).h5_name = "check_status";
    if (!check_warning.empty()) r.add("check.warning", check_warning).h5_name = "check_warning";
    r.add("kappa_eff.x", kappa_eff.x, "a").in_h5 = false;
    r.add("kappa_eff.value", kappa_eff.value, "m v0 / a").in_h5 = false;
    r.add("kappa_eff.error", kappa_eff.error, "m v0 / a").in_h5 = false;
    r.add("kappa_eff.closure", kappa_eff.closure, "m v0 / a").in_h5 = false;
    r.add("kappa_eff.left_out", static_cast<long>(kappa_eff.left_out)).h5_name =
        "kappa_eff_left_out";
  }
  if (!feed_back.empty()) r.add("feed_back", feed_back);
  return r;
}

void RunFit::save(const std::string& path) const {
  H5File h(path, H5File::Mode::Create);
  write_scene_and_program(h, scene);
  h.write("/fit/x", x, "a");
  for (const auto& f : fits) {
    const std::string g = fmt::format("/fit/{}", f.region);
    h.write(fmt::format("{}/kappa", g), {f.kappa, f.kappa_err, f.kappa_jk_err}, "m v0 / a",
            "value, error (normal equations), error (jackknife)");
    h.write(fmt::format("{}/mu", g), {f.mu, f.mu_err, f.mu_jk_err}, "m v0^3 a",
            "value, error (normal equations), error (jackknife)");
    h.attr(g, "correlation", f.correlation);
    h.attr(g, "condition", f.condition);
    h.attr(g, "chi2_dof", f.chi2_dof);
    h.attr(g, "mu_identifiable", static_cast<long>(f.mu_identifiable()));
  }
  for (const auto& c : checks) {
    const std::string g = fmt::format("/fit/{}", c.region);
    const AmplitudeFit& a = c.amplitude;
    auto put = [&](const std::string& name, double v) {
      if (std::isfinite(v)) h.attr(g, name, v);
    };
    if (c.solved) {
      put("kappa_bias", c.kappa_bias()), put("mu_bias", c.mu_bias());
      put("kappa_closure_mean", c.kappa_closure), put("mu_closure_mean", c.mu_closure);
      put("kappa_on_closure_profile", c.kappa_fit), put("mu_on_closure_profile", c.mu_fit);
      put("amplitude_A_bias", c.amplitude_closure.A - 1);
      if (c.amplitude_closure.B_defined) put("amplitude_B_bias", c.amplitude_closure.B - 1);
    }
    const auto finite = [](std::vector<double> v) {
      for (double x : v)
        if (!std::isfinite(x)) return false;
      return true;
    };
    const char* what = "value, error (normal equations), error (jackknife; -1: none)";
    if (finite({a.A, a.A_err})) h.write(g + "/amplitude_A", {a.A, a.A_err, a.A_jk_err}, "1", what);
    if (a.B_defined && finite({a.B, a.B_err, a.correlation})) {
      h.write(g + "/amplitude_B", {a.B, a.B_err, a.B_jk_err}, "1", what);
      put("amplitude_covariance", a.covariance), put("amplitude_correlation", a.correlation);
    }
    put("amplitude_chi2_dof", a.chi2_dof);
  }
  if (!checked_closure.empty()) {
    const std::string k = "/fit/kappa_eff";
    h.write(k + "/x", kappa_eff.x, "a", "centres of the stripes where |dT/dx| > 2 sigma");
    h.write(k + "/value", kappa_eff.value, "m v0 / a", "-q_x / (dT/dx)");
    h.write(k + "/error", kappa_eff.error, "m v0 / a", "from the errors of q_x and dT/dx");
    h.write(k + "/closure", kappa_eff.closure, "m v0 / a",
            "kappa_cl + mu_cl (dn/dx)/(dT/dx) at the measured n, T");
    h.attr(k, "closure", checked_closure);
    h.attr(k, "left_out", static_cast<long>(kappa_eff.left_out));
    h.attr("/fit", "check_closure", checked_closure);
    h.attr("/fit", "check_status", check_status);
    if (!check_warning.empty()) h.attr("/fit", "check_warning", check_warning);
  }
  for (const auto& c : closures) {
    const std::string g = fmt::format("/fit/closures/{}", c.name);
    h.write(fmt::format("{}/kappa_loc", g), c.kappa_loc, "m v0 / a",
            "closure at the measured n(x), T(x)");
    h.write(fmt::format("{}/mu_loc", g), c.mu_loc, "m v0^3 a",
            "closure at the measured n(x), T(x)");
    h.attr(g, "kappa0", c.kappa0);
    h.attr(g, "mu0", c.mu0);
    h.attr(g, "status", c.status);
  }
  h.commit();
}

}  // namespace granflux
