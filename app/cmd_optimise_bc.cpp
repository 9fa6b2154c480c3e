// `granflux optimise-bc RUN.h5 [--family F|all] [--bulk 0.8]`: the family's wall parameters that
// best match the run (coupling/walls/bc_optimise.hpp), or every family side by side
// (coupling/walls/bc_families.hpp).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "app/commands.hpp"
#include "core/output_file.hpp"
#include "coupling/walls/bc_families.hpp"
#include "coupling/walls/bc_optimise.hpp"

namespace granflux::app {

namespace {

struct BcArgs {
  std::string run, family = "all", output;
  std::vector<std::string> sets;
  double bulk = 0.8, wall_layer = 2.0;
  bool json = false, per_wall = false;
};

void print_families(const FamilyComparison& c, const std::string& run) {
  fmt::print(
      "wall families fitted to {} (fit: central {:.2g} of the box; shares: chi^2 of T, n, q_x "
      "within {} "
      "diameters of the walls)\n",
      run, c.bulk, c.wall_layer);
  fmt::print("{:<17} {:>11} {:>11} {:>9} {:>11}  {}\n", "family", "chi2/dof fit", "chi2/dof all",
             "wall share", "chi2+2k", "parameters");
  for (const auto& f : c.families) {
    if (!f.error.empty()) {
      fmt::print("{:<17} {:>11} {:>11} {:>9} {:>11}  {}\n", to_string(f.fit.family), "-", "-", "-",
                 "-", f.error);
      continue;
    }
    std::string params;
    for (size_t i = 0; i < f.fit.names.size(); ++i)
      params += fmt::format("{}{} = {:.5g} ± {:.2g}", i ? ", " : "", f.fit.names[i],
                            f.fit.values[i], f.fit.errors[i]);
    fmt::print("{:<17} {:>11.4g} {:>11.4g} {:>8.1f}% {:>11.5g}  {}\n", to_string(f.fit.family),
               f.fit.chi2_dof, f.chi2_dof_all, 100 * f.wall_layer_share, f.aic,
               params.empty() ? "(none)" : params);
  }
  fmt::print("best: {}\n", c.best);
}

int run_optimise_bc(const BcArgs& a) {
  const std::vector<std::string> fitted = fitted_family_names();
  if (a.family != "all" && std::find(fitted.begin(), fitted.end(), a.family) == fitted.end())
    throw InputError(fmt::format("--family {}: not a fitted family (allowed: all, {})", a.family,
                                 fmt::join(fitted, ", ")));
  const std::string out = a.output.empty() ? default_output(a.run, "_bc.h5") : a.output;
  const OutputGuard guard(out, {a.run});
  const RunData run = load_run(a.run, a.sets);
  if (a.family == "all") {
    const FamilyComparison c =
        compare_families(run.scene, observed_from(run.profiles), a.bulk, a.per_wall, a.wall_layer);
    c.save(out);
    if (a.json)
      print_record(c.record(), true);
    else
      print_families(c, a.run);
    fmt::print(stderr, "granflux optimise-bc: wrote {}\n", out);
    return 0;
  }
  const BcFit fit =
      optimise_bc(run.scene, observed_from(run.profiles),
                  parse_choice<BoundaryFamily>(a.family, "--family"), a.bulk, a.per_wall);
  fit.save(out);
  if (!a.json)
    fmt::print("boundary family {} fitted to {} (bulk {:.2g} of the box, {} points):\n",
               to_string(fit.family), a.run, a.bulk, fit.points);
  print_record(fit.record(), a.json);
  fmt::print(stderr, "granflux optimise-bc: wrote {}\n", out);
  return 0;
}

}  // namespace

std::function<int()> add_optimise_bc(CLI::App& app) {
  auto args = std::make_shared<BcArgs>();
  auto* cmd =
      app.add_subcommand("optimise-bc", "Fit a wall boundary-condition family to a measured run");
  cmd->add_option("RUN", args->run, "Result file of `granflux simulate` with measured T, n, q_x")
      ->required();
  cmd->add_option(
      "--family", args->family,
      "all (default: every family side by side), flux-efficiency, temperature, temperature-jump or "
      "knudsen-layer");
  cmd->add_option("--wall-layer", args->wall_layer,
                  "With --family all: diameters next to each wall whose share of chi^2 is reported "
                  "(default 2)")
      ->check(CLI::Range(0.0, 1e9));
  cmd->add_option("--bulk", args->bulk,
                  "Central fraction of the box whose stripes enter the fit (default 0.8)");
  cmd->add_option("--set", args->sets, "Override closure.* or solver.* (KEY=VALUE, repeatable)");
  cmd->add_flag("--per-wall", args->per_wall,
                "Separate parameters for each wall even when driving is symmetric");
  cmd->add_option("-o,--output", args->output, "HDF5 output (default: <run name>_bc.h5)");
  cmd->add_flag("--json", args->json, "Print the results as JSON on stdout");
  cmd->footer(
      "Examples:\n  granflux optimise-bc fig2_run.h5\n  granflux optimise-bc fig2_run.h5 --family "
      "knudsen-layer\n"
      "  granflux optimise-bc fig2_run.h5 --family flux-efficiency --per-wall");
  return [cmd, args]() -> int { return cmd->parsed() ? run_optimise_bc(*args) : -1; };
}

}  // namespace granflux::app
