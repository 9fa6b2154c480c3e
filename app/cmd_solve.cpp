// `granflux solve SCENE.toml`: theory-only steady profile; summary on stdout, profiles in HDF5.
#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "continuum/closure_registry.hpp"
#include "continuum/diagnostics.hpp"
#include "continuum/result_file.hpp"
#include "continuum/steady_solver.hpp"
#include "core/error.hpp"

namespace granflux::app {

namespace {

struct SolveArgs {
  std::string scene, output, closure, method, scan;
  double tol = 0.0;
  std::vector<std::string> sets;
  bool json = false;
};

nlohmann::json summary_json(const Scene& s, const Closure& c, const SolveReport& r, const Diagnostics& d) {
  nlohmann::json j;
  j["converged"] = r.converged;
  j["method"] = r.method;
  j["closure"] = c.name();
  j["closure_status"] = c.status();
  j["alpha"] = s.alpha;
  if (!r.converged) {
    j["error"] = r.error;
    return j;
  }
  j["pressure"] = r.pressure;
  j["T_center"] = d.T_center;
  j["T_wall_left"] = d.T_wall_left;
  j["T_wall_right"] = d.T_wall_right;
  j["n_center"] = d.n_center;
  j["n_wall_left"] = d.n_wall_left;
  j["n_wall_right"] = d.n_wall_right;
  j["n_min"] = d.n_min;
  j["n_max"] = d.n_max;
  j["T0_mean"] = d.T0_mean;
  j["T0_paper_eq1"] = d.T0_paper_eq1;
  j["T0_homogeneous"] = d.T0_homogeneous;
  j["q_left"] = d.q_left;
  j["q_right"] = d.q_right;
  j["integral_zeta"] = d.integral_zeta;
  j["conservation_residual"] = d.conservation_residual;
  j["error_estimate"] = r.error_estimate.max();
  j["error_estimate_parts"] = {{"T", r.error_estimate.T}, {"n", r.error_estimate.n}, {"q", r.error_estimate.q},
                               {"P", r.error_estimate.P}};
  j["newton_iterations"] = r.newton_iterations;
  j["intervals"] = r.intervals;
  j["segments"] = r.segments;
  j["continuation_steps"] = r.continuation_steps;
  j["solver_seconds"] = r.solver_seconds;
  return j;
}

void print_summary(const Scene& s, const Closure& c, const SolveReport& r, const Diagnostics& d) {
  fmt::print("scene {}: N = {}, Lx = {}, Ly = {}, alpha = {}, phi0 = {:.4f}, v_drive = {:.4g} / {:.4g}\n", s.path, s.N,
             s.Lx, s.Ly, s.alpha, s.phi0(), s.v_left(), s.v_right());
  fmt::print("closure {} [{}] ({}), boundary {}, method {}\n", c.name(), c.status(), c.describe_terms(),
             s.bc.family, r.method);
  if (!r.converged) {
    fmt::print("NOT CONVERGED: {}\n", r.error);
    return;
  }
  fmt::print("  pressure P            {:.10g}\n", r.pressure);
  fmt::print("  T centre / walls      {:.8g} / {:.8g}, {:.8g}\n", d.T_center, d.T_wall_left, d.T_wall_right);
  fmt::print("  n range               [{:.6g}, {:.6g}] (phi max {:.4f}), centre {:.6g}\n", d.n_min, d.n_max,
             d.phi_max, d.n_center);
  fmt::print("  T0 solution           {:.6g}\n", d.T0_mean);
  if (d.T0_paper_eq1 > 0)
    fmt::print("  T0 paper Eq. (1)      {:.6g}   homogeneous estimate {:.6g}\n", d.T0_paper_eq1, d.T0_homogeneous);
  fmt::print("  conservation          q(x_R) - q(x_L) - int zeta = {:.3e} (relative)\n", d.conservation_residual);
  fmt::print("  error estimate        {:.2e} (T {:.1e}, n {:.1e}, q {:.1e}, P {:.1e})\n", r.error_estimate.max(),
             r.error_estimate.T, r.error_estimate.n, r.error_estimate.q, r.error_estimate.P);
  fmt::print("  Newton iterations     {} ({} intervals, {} segments, {} refinements, {} continuation steps)\n",
             r.newton_iterations, r.intervals, r.segments, r.refinements, r.continuation_steps);
  fmt::print("  solver time           {:.3f} ms\n", 1e3 * r.solver_seconds);
}

std::vector<std::string> scene_overrides(const SolveArgs& a) {
  std::vector<std::string> o = a.sets;
  if (!a.closure.empty()) o.push_back("closure.name=\"" + a.closure + "\"");
  if (!a.method.empty()) o.push_back("solver.method=\"" + a.method + "\"");
  if (a.tol > 0) o.push_back(fmt::format("solver.tol={:.17g}", a.tol));
  return o;
}

// --scan KEY=START:STOP:COUNT
std::pair<std::string, std::vector<double>> parse_scan(const std::string& spec) {
  auto eq = spec.find('=');
  std::vector<double> v;
  double a = 0, b = 0;
  int n = 0;
  char c1 = 0, c2 = 0;
  if (eq == std::string::npos ||
      std::sscanf(spec.c_str() + eq + 1, "%lf%c%lf%c%d", &a, &c1, &b, &c2, &n) != 5 || c1 != ':' || c2 != ':' ||
      n < 1 || n > 100000)
    throw InputError(fmt::format("--scan '{}': expected KEY=START:STOP:COUNT with COUNT in [1, 100000]", spec));
  for (int i = 0; i < n; ++i) v.push_back(n == 1 ? a : a + (b - a) * i / (n - 1));
  return {spec.substr(0, eq), v};
}

struct Solved {
  std::unique_ptr<Closure> closure;
  SolveReport rep;
  Diagnostics d;
};

Solved solve_and_write(const Scene& scene, const std::string& out) {
  Solved s;
  s.closure = make_closure(scene);
  s.rep = solve_steady(scene, options_from(scene));
  s.d = diagnose(scene, *s.closure, s.rep);
  H5File f(out, H5File::Mode::Create);
  write_scene_and_program(f, scene);
  write_solution(f, "/continuum", scene, *s.closure, s.rep, s.d);
  return s;
}

}  // namespace

int solve_scene(const Scene& scene, const std::string& out, nlohmann::json* summary) {
  const Solved s = solve_and_write(scene, out);
  if (summary) *summary = summary_json(scene, *s.closure, s.rep, s.d);
  return s.rep.converged ? 0 : 1;
}

namespace {

int run_solve(const SolveArgs& a) {
  std::vector<std::string> overrides = scene_overrides(a);
  Scene scene = load_scene(a.scene, overrides);
  const std::string out = a.output.empty() ? std::filesystem::path(a.scene).stem().string() + ".h5" : a.output;
  if (a.scan.empty()) {
    const Solved s = solve_and_write(scene, out);
    if (a.json) fmt::print("{}\n", summary_json(scene, *s.closure, s.rep, s.d).dump(2));
    else print_summary(scene, *s.closure, s.rep, s.d);
    fmt::print(stderr, "granflux solve: wrote {}\n", out);
    return s.rep.converged ? 0 : 1;
  }
  auto [key, values] = parse_scan(a.scan);
  H5File f(out, H5File::Mode::Create);
  write_scene_and_program(f, scene);
  nlohmann::json all = nlohmann::json::array();
  Guess warm;
  int failures = 0;
  double total = 0.0;
  if (!a.json) fmt::print("{:>14} {:>10} {:>16} {:>14} {:>14} {:>10} {:>9}\n", key, "converged", "pressure",
                          "T_center", "T_wall_left", "error_est", "time_ms");
  for (size_t i = 0; i < values.size(); ++i) {
    std::vector<std::string> o = overrides;
    o.push_back(fmt::format("{}={:.17g}", key, values[i]));
    Scene s = parse_scene(scene.text, scene.path, o);
    auto closure = make_closure(s);
    SolveOptions opt = options_from(s);
    opt.warm = warm.empty() ? nullptr : &warm;
    SolveReport rep = solve_steady(s, opt);
    total += rep.solver_seconds;
    Diagnostics d = diagnose(s, *closure, rep);
    if (rep.converged) warm = rep.guess;
    else ++failures;
    write_solution(f, fmt::format("/scan/point_{:05d}", i), s, *closure, rep, d);
    f.attr(fmt::format("/scan/point_{:05d}", i), "scan_value", values[i]);
    nlohmann::json j = summary_json(s, *closure, rep, d);
    j["scan_value"] = values[i];
    all.push_back(j);
    if (!a.json)
      fmt::print("{:>14.8g} {:>10} {:>16.9g} {:>14.7g} {:>14.7g} {:>10.1e} {:>9.3f}{}\n", values[i], rep.converged,
                 rep.pressure, d.T_center, d.T_wall_left, rep.error_estimate.max(), 1e3 * rep.solver_seconds,
                 rep.converged ? "" : "  " + rep.error);
    fmt::print(stderr, "\rgranflux solve: scan point {}/{}", i + 1, values.size());
  }
  fmt::print(stderr, "\n");
  f.attr("/scan", "key", key);
  f.attr("/scan", "total_solver_seconds", total);
  if (a.json) fmt::print("{}\n", nlohmann::json{{"scan", key}, {"total_solver_seconds", total}, {"points", all}}.dump(2));
  else fmt::print("{} points, {} failed, total solver time {:.2f} ms\n", values.size(), failures, 1e3 * total);
  fmt::print(stderr, "granflux solve: wrote {}\n", out);
  return failures == 0 ? 0 : 1;
}

}  // namespace

std::function<int()> add_solve(CLI::App& app) {
  auto args = std::make_shared<SolveArgs>();
  auto* cmd = app.add_subcommand("solve", "Solve the steady continuum profile of a scene (theory only)");
  cmd->add_option("SCENE", args->scene, "Scene file (TOML)")->required();
  cmd->add_option("-o,--output", args->output, "HDF5 result file (default: <scene name>.h5)");
  cmd->add_option("--closure", args->closure, "Closure name (overrides closure.name); see `granflux closures`");
  cmd->add_option("--method", args->method, "global (collocation) or shooting (multiple shooting)");
  cmd->add_option("--tol", args->tol, "Target relative error of T, n, q, P (overrides solver.tol)");
  cmd->add_option("--set", args->sets, "Override a scene value, KEY=VALUE with a dotted key (repeatable)");
  cmd->add_option("--scan", args->scan, "Warm-started scan KEY=START:STOP:COUNT (e.g. system.alpha=0.995:0.6:100)");
  cmd->add_flag("--json", args->json, "Print the summary as one JSON object on stdout");
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    return run_solve(*args);
  };
}

}  // namespace granflux::app
