// `granflux compare RUN.h5 [--closure NAME ...]`: theory for the run's own scene against its
// measured profiles, stripe-averaged like the measurement; residuals in error bars, calibrated
// chi^2 tests with p-values and the kappa resolution, whole and bulk, an HDF5 file and optionally a
// PNG.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/plot_script.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/scene_edit.hpp"
#include "coupling/workflows.hpp"

namespace granflux::app {

namespace {

struct CompareArgs {
  std::string run, output, png;
  std::vector<std::string> closures, sets;
  double wall_layer = 2.0;
  bool json = false, local = false;
  int groups = 0;
};

void print_local(const LocalFluxTest& t) {
  fmt::print("  local test: q_x = -kappa(n, T) dT/dx - mu(n, T) dn/dx at the measured fields\n");
  fmt::print("  {:<6} {:>5} {:>14} {:>24}\n", "region", "pts", "chi2/dof", "predicted / measured");
  for (const auto& r : t.regions)
    fmt::print("  {:<6} {:>5} {:>14.3g} {:>16.4f} ± {:.4f}\n", r.region, r.points, r.chi2_dof,
               r.ratio, r.ratio_err);
}

void print_eos(const LocalEosTest& t) {
  const std::string amp = amplitude_text(t.amplitude, t.amplitude_err);
  fmt::print(
      "  EOS (bulk): p_xx/(n T) against p*(phi) of {} in {} stripes: chi2/dof {:.3g} ({} dof, p "
      "{}); "
      "collisional pressure measured/closure {}; {}\n",
      t.eos_from, t.x.size(), t.test.chi2_dof(), t.test.dof, p_text(t.test.p_value), amp,
      t.verdict());
}

void print_comparison(const Comparison& c) {
  fmt::print("closure {} [{}]\n", c.closure, c.closure_status);
  fmt::print("  T0  measured {:.6g} ± {:.2g}   theory {:.6g}\n", c.T0_measured, c.T0_measured_err,
             c.T0_theory);
  if (c.measured_family) {
    const MeasuredBoundary& m = c.imposed;
    fmt::print(
        "  family measured: theory on [{:.4g}, {:.4g}] with T = {:.6g} ± {:.2g} and {:.6g} ± "
        "{:.2g} at the ends, "
        "{:.6g} ± {:.2g} disks between\n",
        m.x_left, m.x_right, m.T_left, m.T_left_err, m.T_right, m.T_right_err, m.disks,
        m.disks_err);
    fmt::print("  P   measured {:.6g} ± {:.2g}   predicted {:.6g} ± {:.2g}\n", c.P_measured,
               c.P_measured_err, c.P_theory, c.P_theory_err);
  } else {
    fmt::print("  P   measured {:.6g} ± {:.2g}   theory {:.6g}\n", c.P_measured, c.P_measured_err,
               c.P_theory);
  }
  fmt::print("  {:<6} {:>12} {:>9} {:>12} {:>9} {:>5} {:>14}{}\n", "field", "chi2/dof all", "p all",
             "chi2/dof bulk", "p bulk", "dof", "worst |z| bulk",
             c.measured_family ? "  imposed-value share of the variance" : "");
  for (const auto& f : c.fields)
    fmt::print("  {:<6} {:>12.3g} {:>9} {:>12.3g} {:>9} {:>5} {:>14.3g}{}\n", f.name,
               f.chi2_dof_all, p_text(f.all.p_value), f.chi2_dof_bulk, p_text(f.bulk_test.p_value),
               f.bulk_test.dof, f.worst_z_bulk,
               c.measured_family ? fmt::format("  {:.2f}", f.theory_error_share) : "");
  fmt::print(
      "  T, n, q together: chi2/dof {:.3g} (all, {} dof), {:.3g} (bulk, {} dof, p {}; raw {:.4g}); "
      "{:.0f} % of "
      "the diagonal chi2 lies outside the bulk\n",
      c.chi2_dof_all, c.all.dof, c.chi2_dof_bulk, c.bulk_test.dof,
      c.p_value() < 1e-300 ? "< 1e-300" : fmt::format("= {:.2g}", c.p_value()),
      c.bulk_test.dof > 0 ? c.bulk_test.chi2_raw / c.bulk_test.dof : 0.0, 100 * c.wall_layer_share);
  fmt::print("  covariance: {}\n", c.bulk_test.covariance());
  fmt::print("  verdict (bulk): {}\n", c.verdict());
}

int run_compare(const CompareArgs& a) {
  if (a.wall_layer < 0)
    throw InputError(fmt::format("--wall-layer {}: must be >= 0", a.wall_layer));
  const RunData run = load_run(a.run, a.sets);
  const Observed obs = observed_with_samples(run, a.groups);
  if (obs.T.empty() || obs.n.empty())
    throw InputError(fmt::format("{}: compare needs the measured T and n (observers n, T)", a.run));
  const std::string out = a.output.empty() ? default_output(a.run, "_compare.h5") : a.output;
  const OutputGuard guard(out, {a.run});
  std::unique_ptr<OutputGuard> png_guard;
  if (!a.png.empty())
    png_guard = std::make_unique<OutputGuard>(a.png, std::vector<std::string>{a.run, out}, "--png");
  // --set applies after --closure: a --set closure.name=... overrides it.
  std::vector<SceneEdit> edits = parse_assignments(a.sets);
  const std::vector<ClosureComparison> done =
      compare_closures(run, obs, a.closures, edits, {a.wall_layer, a.local});
  std::vector<Comparison> all;
  nlohmann::json j = nlohmann::json::array();
  for (const ClosureComparison& c : done) {
    all.push_back(c.comparison);
    if (!a.json) {
      print_comparison(c.comparison);
      if (c.eos) print_eos(*c.eos);
      if (c.local) print_local(*c.local);
    }
    j.push_back(c.record().json());
  }
  save_comparisons(out, run.scene, a.run, a.wall_layer, all);
  if (a.json) fmt::print("{}\n", j.dump(2));
  fmt::print(stderr, "granflux compare: wrote {}\n", out);
  if (!a.png.empty()) {
    run_plot_script("plot_compare.py", {out, a.png});
    fmt::print(stderr, "granflux compare: wrote {}\n", a.png);
  }
  return 0;
}

}  // namespace

std::function<int()> add_compare(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand("compare",
                                 "Compare a measured run with continuum theory for its own scene");
  cmd->add_option("RUN", args->run, "Result file of `granflux simulate` with measured profiles")
      ->required();
  cmd->add_option("--closure", args->closures,
                  "Closure(s) to compare (default: the scene's); repeatable");
  cmd->add_option("--set", args->sets,
                  "Override closure.*, solver.* or boundary.* (KEY=VALUE, repeatable)");
  cmd->add_option("--wall-layer", args->wall_layer,
                  "Diameters next to each wall left out of the bulk (default 2)")
      ->check(CLI::Range(0.0, 1e9));
  cmd->add_option("-o,--output", args->output, "HDF5 output (default: <run name>_compare.h5)");
  cmd->add_option("--png", args->png, "Also draw theory, measurement and residuals to this PNG");
  cmd->add_option("--groups", args->groups,
                  "Block groups of the jackknife covariance (default: the blocks at which the "
                  "errors were read)");
  cmd->add_flag("--local", args->local,
                "Also the local test: q_x predicted from the closure at the measured n, T and "
                "their gradients");
  cmd->add_flag("--json", args->json, "Print the summary as JSON on stdout");
  cmd->footer(
      "Examples:\n  granflux compare fig2_run.h5 --closure jenkins-richman --closure garzo-dufty "
      "--png cmp.png");
  return [cmd, args]() -> int { return cmd->parsed() ? run_compare(*args) : -1; };
}

}  // namespace granflux::app
