// `granflux fit RUN.h5`: kappa and mu from the measured q_x, dT/dx and dn/dx over the whole box, the inner
// half and the outer half (coupling/transport_fit.hpp says how), with kappa0, mu0 of each closure for
// comparison, and the command that feeds the fit back as `constant`.
#include <fmt/format.h>

#include "app/commands.hpp"
#include "core/output_file.hpp"
#include "coupling/transport_fit.hpp"

namespace granflux::app {

namespace {

struct FitArgs {
  std::string run, output;
  int groups = 16;
  bool json = false;
};

void print_fit(const RunFit& r) {
  fmt::print("transport coefficients of {} (q = -kappa dT/dx - mu dn/dx; errors: normal equations / jackknife "
             "over {} groups of blocks)\n",
             r.run, r.groups);
  fmt::print("  {:<6} {:>4} {:>26} {:>28} {:>12} {:>8} {:>8} {:>8}\n", "region", "pts", "kappa", "mu", "mu/eps",
             "corr", "cond", "chi2/dof");
  for (const auto& f : r.fits) {
    fmt::print("  {:<6} {:>4} {:>10.5g} ± {:.2g} / {:.2g} {:>11.4g} ± {:.2g} / {:.2g} {:>12.4g} {:>+8.3f} {:>8.3g} "
               "{:>8.3g}\n",
               f.region, f.points, f.kappa, f.kappa_err, f.kappa_jk_err, f.mu, f.mu_err, f.mu_jk_err,
               r.epsilon > 0 ? f.mu / r.epsilon : 0.0, f.correlation, f.condition, f.chi2_dof);
    if (f.ill_conditioned) fmt::print("    warning: {}\n", f.warning);
  }
  fmt::print("  closures at phi0 = {:.4f} and the measured T0 = {:.6g}:\n", r.phi0, r.T0);
  for (const auto& c : r.closures)
    fmt::print("    {:<16} kappa0 = {:.5g}  mu0 = {:.5g}  [{}]\n", c.name, c.kappa0, c.mu0, c.status);
  fmt::print("  feed back as the constant closure:\n    {}\n", r.feed_back);
}

int run_fit(const FitArgs& a) {
  const std::string out = a.output.empty() ? default_output(a.run, "_fit.h5") : a.output;
  const OutputGuard guard(out, {a.run});
  const RunFit r = fit_run(load_run(a.run), a.groups);
  r.save(out);
  if (a.json) print_record(r.record(), true);
  else print_fit(r);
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
  cmd->footer("Example:\n  granflux fit fig2_run.h5 --groups 16");
  return [cmd, args]() -> int { return cmd->parsed() ? run_fit(*args) : -1; };
}

}  // namespace granflux::app
