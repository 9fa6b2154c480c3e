// What compare, fit, optimise-bc and design report: one record each (their --json and text) and the
// HDF5 files they write.
#include <fmt/format.h>

#include "continuum/closure_registry.hpp"
#include "core/error.hpp"
#include "core/file_header.hpp"
#include "core/units.hpp"
#include "coupling/bc_optimise.hpp"
#include "coupling/compare.hpp"
#include "coupling/drive_design.hpp"
#include "coupling/transport_fit.hpp"

namespace granflux {

ResultRecord Comparison::record() const {
  ResultRecord r;
  r.add("closure", closure, "", "closure");
  r.add("closure_status", closure_status, "", "status");
  r.add("closure_eos", closure_eos, "", "equation of state from");
  r.add("verdict", verdict(), "", "T, n, q in the bulk");
  r.add("p_value", bulk_test.p_value, "1", "T, n, q together: p-value (bulk)");
  r.add("dof", static_cast<long>(bulk_test.dof), "", "T, n, q together: degrees of freedom (bulk)");
  r.add("chi2", bulk_test.chi2, "1", "T, n, q together: calibrated chi2 (bulk)");
  r.add("chi2_raw", bulk_test.chi2_raw, "1", "T, n, q together: chi2 with the estimated covariance (bulk)");
  r.add("kappa_resolution", bulk_test.resolution, "1",
        "smallest |kappa_scale - 1| rejected at p = 0.01 with probability 1/2");
  r.add("chi2_dof_all", chi2_dof_all, "1", "T, n, q together: chi2/dof (all)");
  r.add("p_value_all", all.p_value, "1", "T, n, q together: p-value (all)");
  r.add("dof_all", static_cast<long>(all.dof), "", "T, n, q together: degrees of freedom (all)");
  r.add("chi2_dof_bulk", chi2_dof_bulk, "1", "T, n, q together: chi2/dof (bulk)");
  r.add("covariance", bulk_test.covariance(), "", "covariance");
  r.add("shrinkage", bulk_test.shrinkage, "1", "shrinkage of the correlations (bulk)");
  r.add("groups", static_cast<long>(bulk_test.groups), "", "block groups of the covariance");
  r.add("worst_z_bulk", worst_z_bulk, "1", "worst |z| in the bulk");
  r.add("wall_layer_share", wall_layer_share, "1", "share of the chi^2 of T, n, q_x outside the bulk");
  r.add("T0_measured", T0_measured, "m v0^2", "T0 measured");
  r.add("T0_measured_error", T0_measured_err, "m v0^2", "T0 measured, error");
  r.add("T0_theory", T0_theory, "m v0^2", "T0 theory");
  r.add("P_measured", P_measured, "m v0^2 / a^2", "P measured");
  r.add("P_measured_error", P_measured_err, "m v0^2 / a^2", "P measured, error");
  r.add("P_theory", P_theory, "m v0^2 / a^2", "P theory");
  r.add("boundary_family", family, "", "boundary family of the theory");
  if (measured_family) {
    r.add("P_theory_error", P_theory_err, "m v0^2 / a^2", "P theory, error from the imposed values");
    r.add("measured.x_left", imposed.x_left, "a", "inner interval, left end").h5_name = "measured_x_left";
    r.add("measured.x_right", imposed.x_right, "a", "inner interval, right end").h5_name = "measured_x_right";
    r.add("measured.T_left", imposed.T_left, "m v0^2", "T imposed at the left end").h5_name = "measured_T_left";
    r.add("measured.T_left_error", imposed.T_left_err, "m v0^2", "its error").h5_name = "measured_T_left_error";
    r.add("measured.T_right", imposed.T_right, "m v0^2", "T imposed at the right end").h5_name = "measured_T_right";
    r.add("measured.T_right_error", imposed.T_right_err, "m v0^2", "its error").h5_name = "measured_T_right_error";
    r.add("measured.disks", imposed.disks, "1", "disks between the ends").h5_name = "measured_disks";
    r.add("measured.disks_error", imposed.disks_err, "1", "their error").h5_name = "measured_disks_error";
  }
  for (const auto& f : fields) {
    const std::string g = fmt::format("fields.{}.", f.name);
    r.add(fmt::format("{}chi2_dof_all", g), f.chi2_dof_all, "1", f.name + ": chi2/dof (all)").in_h5 = false;
    r.add(fmt::format("{}chi2_dof_bulk", g), f.chi2_dof_bulk, "1", f.name + ": chi2/dof (bulk)").in_h5 = false;
    r.add(fmt::format("{}p_value", g), f.bulk_test.p_value, "1", f.name + ": p-value (bulk)").in_h5 = false;
    r.add(fmt::format("{}dof", g), static_cast<long>(f.bulk_test.dof), "", f.name + ": dof (bulk)").in_h5 = false;
    r.add(fmt::format("{}p_value_all", g), f.all.p_value, "1", f.name + ": p-value (all)").in_h5 = false;
    r.add(fmt::format("{}dof_all", g), static_cast<long>(f.all.dof), "", f.name + ": dof (all)").in_h5 = false;
    r.add(fmt::format("{}worst_z_bulk", g), f.worst_z_bulk, "1", f.name + ": worst |z| (bulk)").in_h5 = false;
    r.add(fmt::format("{}points_bulk", g), static_cast<long>(f.points_bulk), "", f.name + ": points (bulk)").in_h5 = false;
    if (measured_family)
      r.add(fmt::format("{}theory_error_share", g), f.theory_error_share, "1",
            f.name + ": share of the imposed values' errors in the variance").in_h5 = false;
  }
  return r;
}

void Comparison::write(H5File& f) const {
  const std::string g = fmt::format("/compare/{}", closure);
  f.write(fmt::format("{}/x", g), x, "a", "stripe centres");
  f.write(fmt::format("{}/bulk", g), std::vector<double>(bulk.begin(), bulk.end()), "1", "1 for stripes in the bulk");
  for (const auto& fc : fields) {
    f.write(g + fmt::format("/{}/measured", fc.name), fc.measured);
    f.write(g + fmt::format("/{}/error", fc.name), fc.error);
    f.write(g + fmt::format("/{}/theory", fc.name), fc.theory, "", "continuum solution averaged over the stripe");
    f.write(g + fmt::format("/{}/z", fc.name), fc.z, "1", "(measured - theory) / error");
    if (!fc.theory_error.empty())
      f.write(g + fmt::format("/{}/theory_error", fc.name), fc.theory_error, "",
              "the imposed values' errors propagated into the theory");
    f.attr(g + fmt::format("/{}", fc.name), "chi2_dof_bulk", fc.chi2_dof_bulk);
    f.attr(g + fmt::format("/{}", fc.name), "chi2_dof_all", fc.chi2_dof_all);
    f.attr(g + fmt::format("/{}", fc.name), "p_value", fc.bulk_test.p_value);
    f.attr(g + fmt::format("/{}", fc.name), "dof", static_cast<double>(fc.bulk_test.dof));
  }
  record().write_attributes(f, g);
}

void save_comparisons(const std::string& path, const Scene& scene, const std::string& run_path, double wall_layer,
                      const std::vector<Comparison>& comparisons) {
  H5File f(path, H5File::Mode::Create);
  write_scene_and_program(f, scene);
  for (const auto& c : comparisons) c.write(f);
  f.group("/compare");
  f.attr("/compare", "wall_layer", wall_layer);
  f.attr("/compare", "run", run_path);
  f.commit();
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

ResultRecord DriveDesign::record() const {
  ResultRecord r;
  r.add("quantity", quantity, "", "quantity");
  r.add("target", target, "", "target");
  r.add("achieved", achieved, "", "achieved");
  r.add("v_drive", v_drive, "v0", "v_drive");
  r.add("solves", static_cast<long>(solves), "", "solves");
  r.add("seconds", seconds, "s", "time");
  return r;
}

RunFit fit_run(const RunData& run, int groups, const std::string& closure) {
  if (groups < 4 || groups > 1024) throw InputError(fmt::format("--groups {}: allowed 4 to 1024", groups));
  RunFit r;
  r.run = run.path, r.scene = run.scene, r.groups = groups;
  const Observed obs = observed_from(run.profiles);
  r.epsilon = run.scene.epsilon(), r.phi0 = run.scene.phi0(), r.T0 = obs.T0;
  for (const auto& region : fit_regions()) r.fits.push_back(fit_transport(run, region, groups));
  for (int k = 0; k < obs.grid.size(); ++k) r.x.push_back(obs.grid.centre(k));
  const double n0 = 4.0 * r.phi0 / kPi;
  for (const auto& info : registered_closures()) {
    if (info.name == "constant") continue;
    Scene s = run.scene;
    s.closure.name = info.name;
    const auto closure = make_closure(s);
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
  r.feed_back = fmt::format(
      "granflux compare {} --closure constant --set closure.kappa={:.9g} --set closure.mu_value={:.9g} --set "
      "closure.base={}",
      run.path, whole.kappa, whole.mu,
      run.scene.closure.name == "constant" ? run.scene.closure.base : run.scene.closure.name);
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
      if (c.kappa_closure != 0) num(g + "kappa_bias_relative", c.kappa_bias() / std::abs(c.kappa_closure));
      if (c.mu_closure != 0) num(g + "mu_bias_relative", c.mu_bias() / std::abs(c.mu_closure));
    }
    const AmplitudeFit& a = c.amplitude;
    num(g + "amplitude_A", a.A), num(g + "amplitude_A_error", a.A_err);
    num(g + "amplitude_A_error_jackknife", a.A_jk_err);
    r.add(g + "amplitude_B_defined", a.B_defined);
    if (a.B_defined) {
      num(g + "amplitude_B", a.B), num(g + "amplitude_B_error", a.B_err);
      num(g + "amplitude_B_error_jackknife", a.B_jk_err);
      num(g + "amplitude_covariance", a.covariance), num(g + "amplitude_correlation", a.correlation);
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
    r.add("kappa_eff.left_out", static_cast<long>(kappa_eff.left_out)).h5_name = "kappa_eff_left_out";
  }
  r.add("feed_back", feed_back);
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
    h.write(fmt::format("{}/mu", g), {f.mu, f.mu_err, f.mu_jk_err}, "m v0^3 a", "value, error (normal equations), error (jackknife)");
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
    h.write(k + "/closure", kappa_eff.closure, "m v0 / a", "kappa_cl + mu_cl (dn/dx)/(dT/dx) at the measured n, T");
    h.attr(k, "closure", checked_closure);
    h.attr(k, "left_out", static_cast<long>(kappa_eff.left_out));
    h.attr("/fit", "check_closure", checked_closure);
    h.attr("/fit", "check_status", check_status);
    if (!check_warning.empty()) h.attr("/fit", "check_warning", check_warning);
  }
  for (const auto& c : closures) {
    const std::string g = fmt::format("/fit/closures/{}", c.name);
    h.write(fmt::format("{}/kappa_loc", g), c.kappa_loc, "m v0 / a", "closure at the measured n(x), T(x)");
    h.write(fmt::format("{}/mu_loc", g), c.mu_loc, "m v0^3 a", "closure at the measured n(x), T(x)");
    h.attr(g, "kappa0", c.kappa0);
    h.attr(g, "mu0", c.mu0);
    h.attr(g, "status", c.status);
  }
  h.commit();
}

}  // namespace granflux
