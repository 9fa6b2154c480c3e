// `granflux fit RUN.h5`: kappa and mu from the measured q_x, dT/dx and dn/dx over the whole box,
// the inner half and the outer half (coupling/compare/transport_fit.hpp says how), with kappa0, mu0
// of each closure for comparison, and the command that feeds the fit back as `constant`; then what
// a closure allows to identify: the fit's bias on the closure's own solution, q = -A kappa_cl T' -
// B mu_cl n', and kappa_eff = -q/T'.
#include <fmt/format.h>

#include <algorithm>

#include "app/commands.hpp"
#include "coupling/workflows.hpp"

namespace granflux::app {

namespace {

struct FitArgs {
  std::string run, output, closure;
  int groups = 16;
  bool json = false;
};

void print_checks(const RunFit& r) {
  if (r.checked_closure.empty()) return;
  fmt::print(
      "  amplitudes q = -A kappa_cl T' - B mu_cl n' with {} at the measured n, T (A = B = 1: the "
      "closure holds; errors: sandwich / jackknife; bias: A - 1, B - 1 on its own solution):\n",
      r.checked_closure);
  fmt::print("  {:<6} {:>24} {:>24} {:>8} {:>8} {:>10} {:>10}\n", "region", "A", "B", "corr",
             "chi2/dof", "bias A", "bias B");
  for (const auto& c : r.checks) {
    const AmplitudeFit& a = c.amplitude;
    const std::string B = a.B_defined
                              ? fmt::format("{:.4g} ± {:.2g} / {:.2g}", a.B, a.B_err, a.B_jk_err)
                              : std::string("(mu_cl = 0)");
    const std::string bA = c.solved ? fmt::format("{:+.3g}", c.amplitude_closure.A - 1) : "-";
    const bool with_B = c.solved && c.amplitude_closure.B_defined;
    const std::string bB = with_B ? fmt::format("{:+.3g}", c.amplitude_closure.B - 1) : "-";
    const std::string A = fmt::format("{:.4g} ± {:.2g} / {:.2g}", a.A, a.A_err, a.A_jk_err);
    fmt::print("  {:<6} {:>24} {:>24} {:>+8.3f} {:>8.3g} {:>10} {:>10}\n", c.region, A, B,
               a.correlation, a.chi2_dof, bA, bB);
  }
  if (!r.check_warning.empty()) fmt::print("  warning: {}\n", r.check_warning);
  if (!r.checks.empty() && r.checks[0].solved) {
    fmt::print(
        "  bias of this fit on the noise-free {} solution (the run's stripes and error bars): "
        "fit - <closure> over the region\n",
        r.checked_closure);
    fmt::print("  {:<6} {:>10} {:>10} {:>10} {:>8} {:>11} {:>11} {:>11} {:>8}\n", "region",
               "kappa fit", "<kappa_cl>", "bias", "rel", "mu fit", "<mu_cl>", "bias", "rel");
    for (const auto& c : r.checks)
      fmt::print(
          "  {:<6} {:>10.5g} {:>10.5g} {:>+10.3g} {:>+8.3f} {:>11.4g} {:>11.4g} {:>+11.3g} {:>8}\n",
          c.region, c.kappa_fit, c.kappa_closure, c.kappa_bias(), c.kappa_bias() / c.kappa_closure,
          c.mu_fit, c.mu_closure, c.mu_bias(),
          c.mu_closure != 0 ? fmt::format("{:+.3f}", c.mu_bias() / std::abs(c.mu_closure)) : "-");
  }
  const EffectiveConductivity& e = r.kappa_eff;
  fmt::print(
      "  kappa_eff = -q/T' per stripe ({} left out where |T'| < 2 sigma), {}: kappa_cl + mu_cl "
      "n'/T'\n",
      e.left_out, r.checked_closure);
  for (size_t i = 0; i < e.x.size(); ++i)
    fmt::print("    x = {:>8.4g}  {:>9.4g} ± {:<9.2g} {}: {:.4g}\n", e.x[i], e.value[i], e.error[i],
               r.checked_closure, e.closure[i]);
}

void print_fit(const RunFit& r) {
  fmt::print(
      "transport coefficients of {} (q = -kappa dT/dx - mu dn/dx; errors: normal equations / "
      "jackknife "
      "over {} groups of blocks)\n",
      r.run, r.groups);
  fmt::print("  {:<6} {:>4} {:>26} {:>28} {:>12} {:>8} {:>8} {:>8}\n", "region", "pts", "kappa",
             "mu", "mu/eps", "corr", "cond", "chi2/dof");
  for (const auto& f : r.fits) {
    fmt::print(
        "  {:<6} {:>4} {:>10.5g} ± {:.2g} / {:.2g} {:>11.4g} ± {:.2g} / {:.2g} {:>12.4g} {:>+8.3f} "
        "{:>8.3g} "
        "{:>8.3g}\n",
        f.region, f.points, f.kappa, f.kappa_err, f.kappa_jk_err, f.mu, f.mu_err, f.mu_jk_err,
        r.epsilon > 0 ? f.mu / r.epsilon : 0.0, f.correlation, f.condition, f.chi2_dof);
    if (f.ill_conditioned) fmt::print("    warning: {}\n", f.warning);
    if (!f.mu_identifiable())
      fmt::print("    mu not identifiable: its error {:.2g} exceeds |mu| = {:.2g}\n",
                 std::max(f.mu_err, f.mu_jk_err), std::abs(f.mu));
  }
  print_checks(r);
  fmt::print("  closures at phi0 = {:.4f} and the measured T0 = {:.6g}:\n", r.phi0, r.T0);
  for (const auto& c : r.closures)
    fmt::print("    {:<16} kappa0 = {:.5g}  mu0 = {:.5g}  [{}]\n", c.name, c.kappa0, c.mu0,
               c.status);
  fmt::print("  feed back as the constant closure:\n    {}\n", r.feed_back);
}

int run_fit(const FitArgs& a) {
  const std::string out = a.output.empty() ? default_output(a.run, "_fit.h5") : a.output;
  const RunData run = load_run(a.run);
  RunFit r = fit_to_file(run, out, a.groups, a.closure);
  r.feed_back = fmt::format(
      "granflux compare {} --closure constant --set closure.kappa={:.9g} --set "
      "closure.mu_value={:.9g} --set "
      "closure.base={}",
      run.path, r.feed_back_kappa, r.feed_back_mu, r.feed_back_base);
  if (a.json)
    print_record(r.record(), true);
  else
    print_fit(r);
  fmt::print(stderr, "granflux fit: wrote {}\n", out);
  return 0;
}

}  // namespace

std::function<int()> add_fit(CLI::App& app) {
  auto args = std::make_shared<FitArgs>();
  auto* cmd =
      app.add_subcommand("fit", "Fit kappa and mu to a run's measured heat flux and gradients");
  cmd->add_option("RUN", args->run, "Result file of `granflux simulate` with measured T, n, q_x")
      ->required();
  cmd->add_option("--groups", args->groups, "Jackknife groups of blocks (default 16)");
  cmd->add_option("--closure", args->closure,
                  "Closure of the bias, amplitude and kappa_eff checks (default: the run scene's "
                  "closure.name)");
  cmd->add_option("-o,--output", args->output, "HDF5 output (default: <run name>_fit.h5)");
  cmd->add_flag("--json", args->json, "Print the results as JSON on stdout");
  cmd->footer("Example:\n  granflux fit fig2_run.h5 --groups 16");
  return [cmd, args]() -> int { return cmd->parsed() ? run_fit(*args) : -1; };
}

}  // namespace granflux::app
