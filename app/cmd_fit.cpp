// `granflux fit RUN.h5`: kappa and mu from the measured q_x, dT/dx and dn/dx over the whole box, the inner
// half and the outer half (coupling/transport_fit.hpp says how), with kappa_loc(x), mu_loc(x) and
// kappa0, mu0 of each closure for comparison, and the command that feeds the fit back as `constant`.
#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "continuum/closure_registry.hpp"
#include "continuum/result_file.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "coupling/transport_fit.hpp"

namespace granflux::app {

namespace {

struct FitArgs {
  std::string run, output;
  int groups = 16;
  bool json = false;
};

int run_fit(const FitArgs& a) {
  if (a.groups < 4 || a.groups > 1024) throw InputError(fmt::format("--groups {}: allowed 4 to 1024", a.groups));
  const RunData run = load_run(a.run);
  const Observed obs = observed_from(run.profiles);
  const double eps = run.scene.epsilon();
  nlohmann::json j;
  j["heat_flux_convention"] = "q = -kappa dT/dx - mu dn/dx";
  std::vector<TransportFit> fits;
  for (const auto& region : fit_regions()) fits.push_back(fit_transport(run, region, a.groups));
  for (const auto& f : fits) {
    j["fits"][f.region] = {{"kappa", f.kappa},
                           {"kappa_error", f.kappa_err},
                           {"kappa_error_jackknife", f.kappa_jk_err},
                           {"mu", f.mu},
                           {"mu_error", f.mu_err},
                           {"mu_error_jackknife", f.mu_jk_err},
                           {"mu_over_eps", eps > 0 ? f.mu / eps : 0.0},
                           {"covariance", f.covariance},
                           {"correlation", f.correlation},
                           {"condition", f.condition},
                           {"chi2_dof", f.chi2_dof},
                           {"points", f.points},
                           {"ill_conditioned", f.ill_conditioned}};
  }
  // Closure values: local from the measured n(x), T(x); global from phi0 and the measured T0.
  const double n0 = 4.0 * run.scene.phi0() / kPi;
  std::vector<double> x;
  for (int k = 0; k < obs.grid.size(); ++k) x.push_back(obs.grid.centre(k));
  const std::string out = a.output.empty() ? std::filesystem::path(a.run).stem().string() + "_fit.h5" : a.output;
  H5File h(out, H5File::Mode::Create);
  write_scene_and_program(h, run.scene);
  h.write("/fit/x", x, "a");
  for (const auto& f : fits) {
    const std::string g = "/fit/" + f.region;
    h.write(g + "/kappa", {f.kappa, f.kappa_err, f.kappa_jk_err}, "m v0 / a", "value, error (normal equations), error (jackknife)");
    h.write(g + "/mu", {f.mu, f.mu_err, f.mu_jk_err}, "m v0^3 a", "value, error (normal equations), error (jackknife)");
    h.attr(g, "correlation", f.correlation);
    h.attr(g, "condition", f.condition);
    h.attr(g, "chi2_dof", f.chi2_dof);
  }
  for (const auto& info : registered_closures()) {
    if (info.name == "constant") continue;
    Scene s = run.scene;
    s.closure.name = info.name;
    const auto closure = make_closure(s);
    std::vector<double> kl, ml;
    for (int k = 0; k < obs.grid.size(); ++k) {
      const bool ok = obs.f[k] >= 1 && obs.n[k] > 0;
      const auto t = ok ? closure->transport(obs.n[k], obs.T[k]) : Transport<double>{0, 0, 0, 0};
      kl.push_back(t.kappa()), ml.push_back(t.mu);
    }
    const auto t0 = closure->transport(n0, obs.T0);
    h.write("/fit/closures/" + info.name + "/kappa_loc", kl, "m v0 / a", "closure at the measured n(x), T(x)");
    h.write("/fit/closures/" + info.name + "/mu_loc", ml, "m v0^3 a", "closure at the measured n(x), T(x)");
    h.attr("/fit/closures/" + info.name, "kappa0", t0.kappa());
    h.attr("/fit/closures/" + info.name, "mu0", t0.mu);
    h.attr("/fit/closures/" + info.name, "status", closure->status());
    j["closures"][info.name] = {{"kappa0", t0.kappa()}, {"mu0", t0.mu}, {"status", closure->status()}};
  }
  const TransportFit& whole = fits[0];
  const std::string feed = fmt::format(
      "granflux compare {} --closure constant --set closure.kappa={:.9g} --set closure.mu_value={:.9g} --set "
      "closure.base={}",
      a.run, whole.kappa, whole.mu, run.scene.closure.name == "constant" ? run.scene.closure.base : run.scene.closure.name);
  j["feed_back"] = feed;
  if (a.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("transport coefficients of {} (q = -kappa dT/dx - mu dn/dx; errors: normal equations / jackknife "
               "over {} groups of blocks)\n",
               a.run, a.groups);
    fmt::print("  {:<6} {:>4} {:>26} {:>28} {:>12} {:>8} {:>8} {:>8}\n", "region", "pts", "kappa", "mu", "mu/eps",
               "corr", "cond", "chi2/dof");
    for (const auto& f : fits) {
      fmt::print("  {:<6} {:>4} {:>10.5g} ± {:.2g} / {:.2g} {:>11.4g} ± {:.2g} / {:.2g} {:>12.4g} {:>+8.3f} {:>8.3g} "
                 "{:>8.3g}\n",
                 f.region, f.points, f.kappa, f.kappa_err, f.kappa_jk_err, f.mu, f.mu_err, f.mu_jk_err,
                 eps > 0 ? f.mu / eps : 0.0, f.correlation, f.condition, f.chi2_dof);
      if (f.ill_conditioned) fmt::print("    warning: {}\n", f.warning);
    }
    fmt::print("  closures at phi0 = {:.4f} and the measured T0 = {:.6g}:\n", run.scene.phi0(), obs.T0);
    for (const auto& [name, v] : j["closures"].items())
      fmt::print("    {:<16} kappa0 = {:.5g}  mu0 = {:.5g}  [{}]\n", name, v["kappa0"].get<double>(),
                 v["mu0"].get<double>(), v["status"].get<std::string>());
    fmt::print("  feed back as the constant closure:\n    {}\n", feed);
  }
  fmt::print(stderr, "granflux fit: wrote {}\n", out);
  return 0;
}

}  // namespace

std::function<int()> add_fit(CLI::App& app) {
  auto args = std::make_shared<FitArgs>();
  auto* cmd = app.add_subcommand("fit", "Fit kappa and mu to a run's measured heat flux and gradients");
  cmd->add_option("RUN", args->run, "Result file of `granflux simulate` with measured T, n, q_x")->required();
  cmd->add_option("--groups", args->groups, "Jackknife groups of blocks (default 16)");
  cmd->add_option("-o,--output", args->output, "HDF5 output (default: <run name>_fit.h5)");
  cmd->add_flag("--json", args->json, "Print the results as JSON on stdout");
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    return run_fit(*args);
  };
}

}  // namespace granflux::app
