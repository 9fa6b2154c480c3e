// `granflux optimise-bc RUN.h5 --family F [--bulk 0.8]`: the family's wall parameters that best match the
// run; `granflux design SCENE.toml --target T0=...|P=...`: the drive that gives a target (DESIGN.md §5).
#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "continuum/result_file.hpp"
#include "core/error.hpp"
#include "coupling/bc_optimise.hpp"
#include "coupling/drive_design.hpp"

namespace granflux::app {

namespace {

struct BcArgs {
  std::string run, family, output;
  std::vector<std::string> sets;
  double bulk = 0.8;
  bool json = false, per_wall = false;
};

int run_optimise_bc(const BcArgs& a) {
  const RunData run = load_run(a.run, a.sets);
  const BcFit fit = optimise_bc(run.scene, observed_from(run.profiles), a.family, a.bulk, options_from(run.scene),
                                a.per_wall);
  nlohmann::json j{{"family", fit.family}, {"chi2_dof", fit.chi2_dof}, {"points", fit.points},
                   {"solves", fit.solves}, {"iterations", fit.iterations}, {"seconds", fit.seconds}};
  for (size_t i = 0; i < fit.names.size(); ++i)
    j["parameters"][fit.names[i]] = {{"value", fit.values[i]}, {"error", fit.errors[i]}};
  const std::string out = a.output.empty() ? std::filesystem::path(a.run).stem().string() + "_bc.h5" : a.output;
  H5File h(out, H5File::Mode::Create);
  write_scene_and_program(h, fit.fitted);
  h.write("/bc/x", fit.x, "a", "bulk stripe centres");
  h.write("/bc/residual_T", fit.residual_T, "1", "(measured - theory)/error");
  h.write("/bc/residual_n", fit.residual_n, "1", "(measured - theory)/error");
  h.write("/bc/residual_q", fit.residual_q, "1", "(measured - theory)/error");
  h.write("/bc/values", fit.values);
  h.write("/bc/errors", fit.errors);
  h.attr("/bc", "family", fit.family);
  h.attr("/bc", "parameters", fmt::format("{}", fmt::join(fit.names, ", ")));
  h.attr("/bc", "chi2_dof", fit.chi2_dof);
  if (a.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("boundary family {} fitted to {} (bulk {:.2g} of the box, {} points):\n", fit.family, a.run, a.bulk,
               fit.points);
    for (size_t i = 0; i < fit.names.size(); ++i)
      fmt::print("  {:<12} {:.6g} ± {:.2g}\n", fit.names[i], fit.values[i], fit.errors[i]);
    fmt::print("  chi2/dof {:.3g}; {} solves, {} iterations, {:.3f} s\n", fit.chi2_dof, fit.solves, fit.iterations,
               fit.seconds);
  }
  fmt::print(stderr, "granflux optimise-bc: wrote {}\n", out);
  return 0;
}

struct DesignArgs {
  std::string scene, target;
  std::vector<std::string> sets;
  bool json = false;
};

int run_design(const DesignArgs& a) {
  const Scene scene = load_scene(a.scene, a.sets);
  const auto eq = a.target.find('=');
  if (eq == std::string::npos)
    throw InputError(fmt::format("--target '{}': expected T0=VALUE or P=VALUE", a.target));
  double value = 0;
  try {
    size_t used = 0;
    value = std::stod(a.target.substr(eq + 1), &used);
    if (used != a.target.size() - eq - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InputError(fmt::format("--target '{}': '{}' is not a number", a.target, a.target.substr(eq + 1)));
  }
  const DriveDesign d = design_drive(scene, a.target.substr(0, eq), value, options_from(scene));
  if (a.json) {
    fmt::print("{}\n", nlohmann::json{{"quantity", d.quantity}, {"target", d.target}, {"achieved", d.achieved},
                                      {"v_drive", d.v_drive}, {"solves", d.solves}, {"seconds", d.seconds}}
                           .dump(2));
  } else {
    fmt::print("v_drive = {:.9g} gives {} = {:.9g} (target {:.9g}); {} solves, {:.3f} s\n", d.v_drive, d.quantity,
               d.achieved, d.target, d.solves, d.seconds);
    fmt::print("  use: --set walls.left.v_drive={0:.9g} --set walls.right.v_drive={0:.9g}\n", d.v_drive);
  }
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
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    return run_optimise_bc(*args);
  };
}

std::function<int()> add_design(CLI::App& app) {
  auto args = std::make_shared<DesignArgs>();
  auto* cmd = app.add_subcommand("design", "Find the drive v_drive that gives a target T0 or P (continuum)");
  cmd->add_option("SCENE", args->scene, "Scene file (TOML)")->required();
  cmd->add_option("--target", args->target, "T0=VALUE or P=VALUE")->required();
  cmd->add_option("--set", args->sets, "Override a scene value, KEY=VALUE (repeatable)");
  cmd->add_flag("--json", args->json, "Print the result as JSON on stdout");
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    return run_design(*args);
  };
}

}  // namespace granflux::app
