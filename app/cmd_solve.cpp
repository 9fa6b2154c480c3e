// `granflux solve SCENE.toml`: theory-only steady profile; summary on stdout, profiles in HDF5.
#include <fmt/format.h>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "coupling/workflows.hpp"

namespace granflux::app {

namespace {

struct SolveArgs {
  std::string scene, output, closure, method, scan;
  std::string tol;  // as given: validated as solver.tol is
  std::vector<std::string> sets;
  bool json = false;
};

int run_scan(const Scene& scene, const SolveArgs& a, const std::string& out) {
  auto [key, values] = parse_scan_spec(a.scan);
  const ParameterScan scan = scan_parameter(scene, key, values, [](size_t i, size_t n) {
    fmt::print(stderr, "\rgranflux solve: scan point {}/{}", i, n);
  });
  fmt::print(stderr, "\n");
  scan.save(out);
  nlohmann::json all = nlohmann::json::array();
  if (!a.json)
    fmt::print("{:>14} {:>10} {:>16} {:>14} {:>14} {:>10} {:>9}\n", key, "converged", "pressure",
               "T_center", "T_wall_left", "error_est", "time_ms");
  for (size_t i = 0; i < values.size(); ++i) {
    const SteadySolution& s = scan.points[i];
    const SolveReport& r = s.report();
    nlohmann::json j = s.summary().json();
    j["scan_value"] = values[i];
    all.push_back(j);
    if (!a.json)
      fmt::print("{:>14.8g} {:>10} {:>16.9g} {:>14.7g} {:>14.7g} {:>10.1e} {:>9.3f}{}\n", values[i],
                 r.converged, r.pressure, s.diagnostics().T_center, s.diagnostics().T_wall_left,
                 r.error_estimate.max(), 1e3 * r.solver_seconds, r.converged ? "" : "  " + r.error);
  }
  if (a.json)
    fmt::print("{}\n", nlohmann::json{{"scan", key},
                                      {"total_solver_seconds", scan.total_solver_seconds},
                                      {"points", all}}
                           .dump(2));
  else
    fmt::print("{} points, {} failed, total solver time {:.2f} ms\n", values.size(), scan.failures,
               1e3 * scan.total_solver_seconds);
  fmt::print(stderr, "granflux solve: wrote {}\n", out);
  return scan.failures == 0 ? 0 : 1;
}

int run_solve(const SolveArgs& a) {
  std::vector<std::string> o = a.sets;
  if (!a.closure.empty()) o.push_back("closure.name=\"" + a.closure + "\"");
  if (!a.method.empty()) o.push_back("solver.method=\"" + a.method + "\"");
  if (!a.tol.empty()) o.push_back("solver.tol=" + a.tol);
  const Scene scene = load_scene(a.scene, o);
  const std::string out = a.output.empty() ? default_output(a.scene, ".h5") : a.output;
  if (!a.scan.empty()) {
    const OutputGuard guard(out, {a.scene});
    return run_scan(scene, a, out);
  }
  const SteadySolution s = solve_to_file(scene, out, {a.scene});
  if (!a.json)
    fmt::print(
        "scene {}: N = {}, Lx = {}, Ly = {}, alpha = {}, phi0 = {:.4f}, v_drive = {:.4g} / "
        "{:.4g}\n",
        scene.path, scene.N, scene.Lx, scene.Ly, scene.alpha, scene.phi0(), scene.v_left(),
        scene.v_right());
  print_record(s.summary(), a.json);
  fmt::print(stderr, "granflux solve: wrote {}\n", out);
  return s.converged() ? 0 : 1;
}

}  // namespace

std::function<int()> add_solve(CLI::App& app) {
  auto args = std::make_shared<SolveArgs>();
  auto* cmd =
      app.add_subcommand("solve", "Solve the steady continuum profile of a scene (theory only)");
  cmd->add_option("SCENE", args->scene, "Scene file (TOML)")->required();
  cmd->add_option("-o,--output", args->output, "HDF5 result file (default: <scene name>.h5)");
  cmd->add_option("--closure", args->closure,
                  "Closure name (overrides closure.name); see `granflux closures`");
  cmd->add_option("--method", args->method, "global (collocation) or shooting (multiple shooting)");
  cmd->add_option("--tol", args->tol, "Target relative error of T, n, q, P (overrides solver.tol)");
  cmd->add_option("--set", args->sets,
                  "Override a scene value, KEY=VALUE with a dotted key (repeatable)");
  cmd->add_option("--scan", args->scan,
                  "Warm-started scan KEY=START:STOP:COUNT (e.g. system.alpha=0.995:0.6:100)");
  cmd->add_flag("--json", args->json, "Print the summary as one JSON object on stdout");
  cmd->footer(
      "Examples:\n  granflux solve examples/fig2.toml --closure garzo-dufty\n"
      "  granflux solve examples/fig2.toml --scan system.alpha=0.995:0.6:50 -o scan.h5");
  return [cmd, args]() -> int { return cmd->parsed() ? run_solve(*args) : -1; };
}

}  // namespace granflux::app
