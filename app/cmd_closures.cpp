// `granflux closures`: the registered closures with their status labels; with --against RUN...,
// ranked by their bulk chi^2/dof against measured runs (coupling/compare/closure_ranking.hpp).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "continuum/closure_registry.hpp"
#include "core/choices.hpp"
#include "core/error.hpp"
#include "coupling/compare/closure_ranking.hpp"

namespace granflux::app {

namespace {

int print_ranking(const std::vector<std::string>& runs, double wall_layer,
                  std::optional<BoundaryFamily> boundary, int groups, const std::string& eos,
                  const std::vector<std::string>& extra, bool json) {
  const std::vector<ClosureRank> rows =
      rank_closures(runs, wall_layer, boundary, groups, eos, extra);
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& r : rows)
      out.push_back({{"closure", r.name},
                     {"status", r.status},
                     {"chi2_dof_bulk", r.chi2_dof_bulk},
                     {"chi2_dof_bulk_err", r.chi2_dof_bulk_err},
                     {"chi2_raw_dof", r.chi2_raw_dof},
                     {"error_from", r.error_from},
                     {"chi2_dof_runs", r.chi2_dof_runs},
                     {"worst_z_bulk", r.worst_z_bulk},
                     {"p_value", r.p_value},
                     {"dof", r.dof},
                     {"kappa_resolution", r.kappa_resolution},
                     {"verdict", r.verdict},
                     {"p_value_runs", r.p_value_runs},
                     {"kappa_resolution_runs", r.kappa_resolution_runs},
                     {"eos",
                      {{"from", r.eos_from},
                       {"p_value", r.eos.p_value},
                       {"dof", r.eos.dof},
                       {"chi2_dof", r.eos.chi2_dof()},
                       {"pstar_resolution", r.eos.resolution},
                       {"amplitude", r.eos_amplitude},
                       {"amplitude_error", r.eos_amplitude_err},
                       {"verdict", r.eos_verdict}}},
                     {"error", r.error}});
    fmt::print("{}\n", out.dump(2));
    return 0;
  }
  fmt::print("{:<16} {:>22} {:>9} {:>10} {:>6} {:>9} {:>17}  {}\n", "closure", "chi2/dof bulk",
             "raw", "p", "dof", "EOS p", "EOS amplitude", "verdict [status]");
  for (const auto& r : rows) {
    const std::string eos_p = r.eos.dof > 0 ? p_text(r.eos.p_value) : "-";
    const std::string amp = amplitude_text(r.eos_amplitude, r.eos_amplitude_err);
    if (r.error.empty())
      fmt::print("{:<16} {:>22} {:>9.4g} {:>10} {:>6} {:>9} {:>17}  {} [{}]\n", r.name,
                 fmt::format("{:.4g} ± {:.2g}", r.chi2_dof_bulk, r.chi2_dof_bulk_err),
                 r.chi2_raw_dof, p_text(r.p_value), r.dof, eos_p, amp, r.verdict, r.status);
    else
      fmt::print("{:<16} {:>22} {:>9} {:>10} {:>6} {:>9} {:>17}  [{}] {}\n", r.name, "-", "-", "-",
                 "-", eos_p, amp, r.status, r.error);
  }
  if (!eos.empty())
    fmt::print("(every closure with the equation of state of {}: ranked by transport alone)\n",
               eos);
  fmt::print(
      "(chi2/dof: calibrated, the chi2_dof quantile of p; raw: with the estimated covariance, the "
      "misfit's "
      "size)\n(EOS: p_xx/(n T) against p*(phi) in the bulk stripes; amplitude: measured "
      "collisional pressure "
      "over the closure's)\n");
  if (boundary == BoundaryFamily::Measured)
    fmt::print(
        "(T, n, q_x between the inner points of the measured family, averaged over {} run(s); best "
        "first)\n",
        runs.size());
  else
    fmt::print(
        "(T, n, q_x in the bulk, wall layer {} diameters, averaged over {} run(s); best first)\n",
        wall_layer, runs.size());
  fmt::print("(error: {})\n", runs.size() >= 2
                                  ? "standard error of the mean over the runs"
                                  : "spread of a noncentral chi^2 for one run; give several runs");
  return 0;
}

}  // namespace

std::function<int()> add_closures(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "closures", "List the registered constitutive closures and their status labels");
  auto json = std::make_shared<bool>(false);
  auto against = std::make_shared<std::vector<std::string>>();
  auto layer = std::make_shared<double>(2.0);
  auto boundary = std::make_shared<std::string>();
  auto groups = std::make_shared<int>(0);
  auto eos = std::make_shared<std::string>();
  auto extra = std::make_shared<std::vector<std::string>>();
  cmd->add_flag("--json", *json, "Print the list as JSON on stdout");
  cmd->add_option("--against", *against,
                  "Rank the closures by their bulk chi^2/dof against these runs");
  cmd->add_option("--wall-layer", *layer,
                  "With --against: diameters next to each wall left out (default 2)")
      ->check(CLI::Range(0.0, 1e9));
  cmd->add_option("--boundary", *boundary,
                  "With --against: the theory's boundary family (default: each run's own; "
                  "measured: the inner test)")
      ->check(CLI::IsMember(choice_names<BoundaryFamily>()));
  cmd->add_option("--groups", *groups,
                  "With --against: block groups of the jackknife covariance (default: automatic)");
  cmd->add_option(
      "--eos", *eos,
      "With --against: every closure uses this closure's equation of state (closure.eos), so that "
      "transport is ranked alone");
  cmd->add_option("--closure", *extra,
                  "With --against: also rank these (learnt:FILE from granflux learn; judged only "
                  "on runs it was not learnt from)");
  cmd->footer(
      "Examples:\n  granflux closures\n  granflux closures --against fig2_run.h5 --boundary "
      "measured\n"
      "  granflux closures --against run1.h5 run2.h5 --eos garzo-dufty\n"
      "  granflux closures --against held_out.h5 --closure learnt:learnt.h5 --boundary measured");
  return [cmd, json, against, layer, boundary, groups, eos, extra]() -> int {
    if (!cmd->parsed()) return -1;
    if (!boundary->empty() && against->empty())
      throw InputError(fmt::format("--boundary {}: only with --against RUN...", *boundary));
    if (!extra->empty() && against->empty())
      throw InputError(fmt::format("--closure {}: only with --against RUN...", extra->front()));
    if (!eos->empty() && against->empty())
      throw InputError(fmt::format("--eos {}: only with --against RUN...", *eos));
    const auto list = registered_closures();
    if (!eos->empty()) {
      std::vector<std::string> names;
      for (const auto& c : list)
        if (c.name != "constant") names.push_back(c.name);
      if (std::find(names.begin(), names.end(), *eos) == names.end())
        throw InputError(
            fmt::format("--eos {}: not a closure with its own equation of state (allowed: {})",
                        *eos, fmt::join(names, ", ")));
    }
    std::optional<BoundaryFamily> family;
    if (!boundary->empty()) family = parse_choice<BoundaryFamily>(*boundary, "--boundary");
    if (!against->empty())
      return print_ranking(*against, *layer, family, *groups, *eos, *extra, *json);
    if (*json) {
      nlohmann::json out = nlohmann::json::array();
      for (const auto& c : list)
        out.push_back({{"name", c.name}, {"status", c.status}, {"description", c.description}});
      fmt::print("{}\n", out.dump(2));
      return 0;
    }
    for (const auto& c : list) fmt::print("{:<16} [{}]\n    {}\n", c.name, c.status, c.description);
    fmt::print(
        "learnt:FILE      [learnt from runs]\n    A closure granflux learn wrote: a built-in "
        "closure times corrections in (phi, alpha) (closure.name = \"learnt:FILE\")\n");
    return 0;
  };
}

}  // namespace granflux::app
