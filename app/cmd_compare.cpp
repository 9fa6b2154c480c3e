// `granflux compare RUN.h5 [--closure NAME ...]`: theory for the run's own scene against its measured
// profiles, stripe-averaged like the measurement; residuals in error bars, chi^2/dof whole and bulk,
// an HDF5 file and optionally a PNG. `granflux closures --against RUN.h5 ...` ranks closures this way.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "continuum/closure_registry.hpp"
#include "continuum/result_file.hpp"
#include "core/error.hpp"
#include "coupling/compare.hpp"

namespace granflux::app {

namespace {

struct CompareArgs {
  std::string run, output, png;
  std::vector<std::string> closures, sets;
  double wall_layer = 2.0;
  bool json = false;
};

Scene with_closure(const RunData& run, const std::string& name, const std::vector<std::string>& sets) {
  std::vector<std::string> o = sets;
  if (!name.empty()) o.insert(o.begin(), "closure.name=" + name);
  return load_run(run.path, o).scene;
}

nlohmann::json comparison_json(const Comparison& c) {
  nlohmann::json j{{"closure", c.closure},
                   {"closure_status", c.closure_status},
                   {"chi2_dof_all", c.chi2_dof_all},
                   {"chi2_dof_bulk", c.chi2_dof_bulk},
                   {"worst_z_bulk", c.worst_z_bulk},
                   {"T0_measured", c.T0_measured},
                   {"T0_measured_error", c.T0_measured_err},
                   {"T0_theory", c.T0_theory},
                   {"P_measured", c.P_measured},
                   {"P_measured_error", c.P_measured_err},
                   {"P_theory", c.P_theory}};
  for (const auto& f : c.fields)
    j["fields"][f.name] = {{"chi2_dof_all", f.chi2_dof_all}, {"chi2_dof_bulk", f.chi2_dof_bulk},
                           {"worst_z_bulk", f.worst_z_bulk}, {"points_bulk", f.points_bulk}};
  return j;
}

void write_comparison(H5File& f, const Comparison& c) {
  const std::string g = "/compare/" + c.closure;
  f.write(g + "/x", c.x, "a", "stripe centres");
  std::vector<double> bulk(c.bulk.begin(), c.bulk.end());
  f.write(g + "/bulk", bulk, "1", "1 for stripes in the bulk");
  for (const auto& fc : c.fields) {
    f.write(g + "/" + fc.name + "/measured", fc.measured);
    f.write(g + "/" + fc.name + "/error", fc.error);
    f.write(g + "/" + fc.name + "/theory", fc.theory, "", "continuum solution averaged over the stripe");
    f.write(g + "/" + fc.name + "/z", fc.z, "1", "(measured - theory) / error");
    f.attr(g + "/" + fc.name, "chi2_dof_bulk", fc.chi2_dof_bulk);
    f.attr(g + "/" + fc.name, "chi2_dof_all", fc.chi2_dof_all);
  }
  f.attr(g, "closure_status", c.closure_status);
  f.attr(g, "chi2_dof_all", c.chi2_dof_all);
  f.attr(g, "chi2_dof_bulk", c.chi2_dof_bulk);
  f.attr(g, "T0_theory", c.T0_theory);
  f.attr(g, "P_theory", c.P_theory);
  f.attr(g, "T0_measured", c.T0_measured);
  f.attr(g, "P_measured", c.P_measured);
}

void print_comparison(const Comparison& c) {
  fmt::print("closure {} [{}]\n", c.closure, c.closure_status);
  fmt::print("  T0  measured {:.6g} ± {:.2g}   theory {:.6g}\n", c.T0_measured, c.T0_measured_err, c.T0_theory);
  fmt::print("  P   measured {:.6g} ± {:.2g}   theory {:.6g}\n", c.P_measured, c.P_measured_err, c.P_theory);
  fmt::print("  {:<6} {:>14} {:>14} {:>14}\n", "field", "chi2/dof all", "chi2/dof bulk", "worst |z| bulk");
  for (const auto& f : c.fields)
    fmt::print("  {:<6} {:>14.3g} {:>14.3g} {:>14.3g}\n", f.name, f.chi2_dof_all, f.chi2_dof_bulk, f.worst_z_bulk);
  fmt::print("  T, n, q together: chi2/dof {:.3g} (all), {:.3g} (bulk)\n", c.chi2_dof_all, c.chi2_dof_bulk);
}

int run_compare(const CompareArgs& a) {
  if (a.wall_layer < 0) throw InputError(fmt::format("--wall-layer {}: must be >= 0", a.wall_layer));
  const RunData run = load_run(a.run, a.sets);
  const Observed obs = observed_from(run.profiles);
  if (obs.T.empty() || obs.n.empty())
    throw InputError(fmt::format("{}: compare needs the measured T and n (observers n, T)", a.run));
  std::vector<std::string> names = a.closures;
  if (names.empty()) names.push_back(run.scene.closure.name);
  const std::string out =
      a.output.empty() ? std::filesystem::path(a.run).stem().string() + "_compare.h5" : a.output;
  nlohmann::json all = nlohmann::json::array();
  {
    H5File f(out, H5File::Mode::Create);
    write_scene_and_program(f, run.scene);
    for (const auto& name : names) {
      const Scene s = with_closure(run, name, a.sets);
      const Comparison c = compare_run(s, obs, a.wall_layer, options_from(s));
      write_comparison(f, c);
      all.push_back(comparison_json(c));
      if (!a.json) print_comparison(c);
    }
    f.attr("/compare", "wall_layer", a.wall_layer);
    f.attr("/compare", "run", a.run);
  }
  if (a.json) fmt::print("{}\n", all.dump(2));
  fmt::print(stderr, "granflux compare: wrote {}\n", out);
  if (!a.png.empty()) {
    const std::string script = std::string(GRANFLUX_SOURCE_DIR) + "/examples/plot_compare.py";
    const std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}' '{}' 1>&2", script, out, a.png);
    if (std::system(cmd.c_str()) != 0) throw ComputeError(fmt::format("--png: the plot script failed ({})", cmd));
    fmt::print(stderr, "granflux compare: wrote {}\n", a.png);
  }
  return 0;
}

}  // namespace

int rank_closures(const std::vector<std::string>& runs, double wall_layer, bool json) {
  struct Row {
    std::string name, status;
    double chi2 = 0, worst = 0;
    std::string error;
  };
  std::vector<Row> rows;
  for (const auto& info : registered_closures()) {
    if (info.name == "constant") continue;  // needs fitted numbers, see `granflux fit`
    Row r{info.name, info.status, 0.0, 0.0, ""};
    int count = 0;
    for (const auto& path : runs) {
      const RunData run = load_run(path, {"closure.name=" + info.name});
      try {
        const Comparison c = compare_run(run.scene, observed_from(run.profiles), wall_layer, options_from(run.scene));
        r.chi2 += c.chi2_dof_bulk, r.worst = std::max(r.worst, c.worst_z_bulk), ++count;
      } catch (const ComputeError& e) {
        r.error = e.what();
      }
    }
    if (count) r.chi2 /= count;
    rows.push_back(r);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    if (a.error.empty() != b.error.empty()) return a.error.empty();
    return a.chi2 < b.chi2;
  });
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& r : rows)
      out.push_back({{"closure", r.name}, {"status", r.status}, {"chi2_dof_bulk", r.chi2}, {"worst_z_bulk", r.worst},
                     {"error", r.error}});
    fmt::print("{}\n", out.dump(2));
    return 0;
  }
  fmt::print("{:<16} {:>14} {:>14}  {}\n", "closure", "chi2/dof bulk", "worst |z|", "status");
  for (const auto& r : rows) {
    if (r.error.empty()) fmt::print("{:<16} {:>14.4g} {:>14.3g}  [{}]\n", r.name, r.chi2, r.worst, r.status);
    else fmt::print("{:<16} {:>14} {:>14}  [{}] {}\n", r.name, "-", "-", r.status, r.error);
  }
  fmt::print("(T, n, q_x in the bulk, wall layer {} diameters, averaged over {} run(s); best first)\n", wall_layer,
             runs.size());
  return 0;
}

std::function<int()> add_compare(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand("compare", "Compare a measured run with continuum theory for its own scene");
  cmd->add_option("RUN", args->run, "Result file of `granflux simulate` with measured profiles")->required();
  cmd->add_option("--closure", args->closures, "Closure(s) to compare (default: the scene's); repeatable");
  cmd->add_option("--set", args->sets, "Override closure.*, solver.* or boundary.* (KEY=VALUE, repeatable)");
  cmd->add_option("--wall-layer", args->wall_layer, "Diameters next to each wall left out of the bulk (default 2)");
  cmd->add_option("-o,--output", args->output, "HDF5 output (default: <run name>_compare.h5)");
  cmd->add_option("--png", args->png, "Also draw theory, measurement and residuals to this PNG");
  cmd->add_flag("--json", args->json, "Print the summary as JSON on stdout");
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    return run_compare(*args);
  };
}

}  // namespace granflux::app
