// `granflux optimise-bc RUN.h5 --family F [--bulk 0.8]`: the family's wall parameters that best match
// the run (coupling/bc_optimise.hpp).
#include <fmt/format.h>

#include "app/commands.hpp"
#include "core/output_file.hpp"
#include "coupling/bc_optimise.hpp"

namespace granflux::app {

namespace {

struct BcArgs {
  std::string run, family, output;
  std::vector<std::string> sets;
  double bulk = 0.8;
  bool json = false, per_wall = false;
};

int run_optimise_bc(const BcArgs& a) {
  const std::string out = a.output.empty() ? default_output(a.run, "_bc.h5") : a.output;
  const OutputGuard guard(out, {a.run});
  const RunData run = load_run(a.run, a.sets);
  const BcFit fit = optimise_bc(run.scene, observed_from(run.profiles), parse_choice<BoundaryFamily>(a.family, "--family"),
                                a.bulk, a.per_wall);
  fit.save(out);
  if (!a.json)
    fmt::print("boundary family {} fitted to {} (bulk {:.2g} of the box, {} points):\n", fit.family, a.run, a.bulk,
               fit.points);
  print_record(fit.record(), a.json);
  fmt::print(stderr, "granflux optimise-bc: wrote {}\n", out);
  return 0;
}

}  // namespace

std::function<int()> add_optimise_bc(CLI::App& app) {
  auto args = std::make_shared<BcArgs>();
  auto* cmd = app.add_subcommand("optimise-bc", "Fit a wall boundary-condition family to a measured run");
  cmd->add_option("RUN", args->run, "Result file of `granflux simulate` with measured T, n, q_x")->required();
  cmd->add_option("--family", args->family, "flux-efficiency, temperature or temperature-jump")->required();
  cmd->add_option("--bulk", args->bulk, "Central fraction of the box whose stripes enter the fit (default 0.8)");
  cmd->add_option("--set", args->sets, "Override closure.* or solver.* (KEY=VALUE, repeatable)");
  cmd->add_flag("--per-wall", args->per_wall, "Separate parameters for each wall even when driving is symmetric");
  cmd->add_option("-o,--output", args->output, "HDF5 output (default: <run name>_bc.h5)");
  cmd->add_flag("--json", args->json, "Print the results as JSON on stdout");
  cmd->footer("Example:\n  granflux optimise-bc fig2_run.h5 --family flux-efficiency --per-wall");
  return [cmd, args]() -> int { return cmd->parsed() ? run_optimise_bc(*args) : -1; };
}

}  // namespace granflux::app
