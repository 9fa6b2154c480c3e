// `granflux sweep SWEEP.toml`: every point of a grid or list of scenes, simulated and/or solved, on
// a thread pool (or MPI ranks when built with GRANFLUX_MPI and started by mpirun), resumable,
// gathered into one HDF5 file with a group per point and a summary table
// (coupling/sweeps/sweep.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/scene.hpp"
#include "coupling/sweeps/sweep_ranks.hpp"

namespace granflux::app {

namespace {

struct SweepArgs {
  std::string sweep;
  int threads = -1;
  bool json = false;
};

void print_table(const SweepSpec& spec, const SweepTable& t, bool json) {
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (size_t i = 0; i < spec.points.size(); ++i)
      j.push_back({{"overrides", spec.points[i].label()}, {"summary", t.sums[i]}});
    fmt::print("{}\n", j.dump(2));
    return;
  }
  // The keys whose values differ between points (all keys for one point), each its own column, and
  // the quantities named by their source.
  auto value_of = [&](size_t i, const std::string& key) -> std::string {
    for (const SceneEdit& e : spec.points[i].edits)
      if (e.key == key) return toml_literal(e.value);
    return "-";
  };
  std::vector<std::string> keys;
  for (const auto& key : spec.keys) {
    bool varies = spec.points.size() < 2;
    for (size_t i = 1; i < spec.points.size(); ++i)
      varies = varies || value_of(i, key) != value_of(0, key);
    if (varies) keys.push_back(key);
  }
  std::vector<size_t> width;
  for (const auto& key : keys) {
    size_t w = key.size();
    for (size_t i = 0; i < spec.points.size(); ++i) w = std::max(w, value_of(i, key).size());
    width.push_back(w);
  }
  const std::pair<const char*, const char*> quantities[] = {
      {"theory.pressure", "P theory"},
      {"theory.T0_mean", "T0 theory"},
      {"sim.mean_kinetic_energy_per_particle", "KE/N simulated"},
      {"sim.pressure", "P simulated"},
      {"sim.collisions", "collisions"},
      {"sim.cpu_seconds", "CPU s"}};
  std::vector<std::pair<std::string, std::string>> show;
  for (const auto& [column, title] : quantities)
    if (t.columns.count(column)) show.emplace_back(column, title);
  fmt::print("{:>5}", "point");
  for (size_t k = 0; k < keys.size(); ++k) fmt::print("  {:<{}}", keys[k], width[k]);
  for (const auto& q : show) fmt::print(" {:>14}", q.second);
  fmt::print("\n");
  for (size_t i = 0; i < spec.points.size(); ++i) {
    fmt::print("{:>5}", spec.points[i].index);
    for (size_t k = 0; k < keys.size(); ++k) fmt::print("  {:<{}}", value_of(i, keys[k]), width[k]);
    for (const auto& q : show)
      fmt::print(" {:>14.6g}", t.sums[i].count(q.first) ? t.sums[i].at(q.first) : 0.0);
    fmt::print("\n");
  }
}

int run_sweep(const SweepArgs& a) {
  SweepSpec spec = load_sweep(a.sweep);
  if (a.threads >= 0) spec.threads = a.threads;
  check_points(spec);  // every point must be a valid scene before anything runs
  install_interrupt_handlers();
  SweepRanks ranks;
  std::unique_ptr<OutputGuard>
      guard;  // one sweep at a time per output; the other ranks work for rank 0
  if (ranks.is_root())
    guard = std::make_unique<OutputGuard>(
        spec.output, std::vector<std::string>{spec.path, spec.scene_path}, "sweep.output");
  auto runner = [&](const SweepPoint& p, const std::string& dir) {
    return run_sweep_point(spec, p, dir, &interrupt_signal());
  };
  int ran = 0;
  try {
    ran = ranks.active()
              ? ranks.run(spec, runner)
              : run_on_pool(spec, runner, spec.threads, &interrupt_signal(), [](int d, int t) {
                  fmt::print(stderr, "granflux sweep: {}/{} points\n", d, t);
                });
  } catch (const ComputeError&) {
    if (!interrupt_signal()) throw;
  }
  if (interrupt_signal()) {
    fmt::print(
        stderr,
        "granflux sweep: interrupted; finished points are kept in {} (run again to continue)\n",
        spec.workdir);
    return 130;
  }
  int missing = 0;
  for (const auto& p : spec.points) missing += !point_done(spec, p.index);
  if (!ranks.is_root()) return 0;
  if (missing) throw ComputeError(fmt::format("sweep: {} points are not finished", missing));
  print_table(spec, gather_sweep(spec), a.json);
  fmt::print(stderr, "granflux sweep: {} points ({} run now, {} from earlier), wrote {}\n",
             spec.points.size(), ran, spec.points.size() - ran, spec.output);
  return 0;
}

}  // namespace

std::function<int()> add_sweep(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand(
      "sweep", "Run a grid or list of scenes (simulation and/or theory), resumable");
  cmd->add_option("SWEEP", args->sweep,
                  "Sweep file (TOML: [sweep] scene, run; [grid] or [[points]])")
      ->required();
  cmd->add_option("--threads", args->threads,
                  "Worker threads (default: sweep.threads, 0 = all cores)")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("--json", args->json, "Print the gathered summary as JSON on stdout");
  cmd->footer(
      "Examples:\n  granflux sweep alpha_sweep.toml --threads 2\n  mpirun -n 4 granflux sweep "
      "alpha_sweep.toml");
  return [cmd, args]() -> int { return cmd->parsed() ? run_sweep(*args) : -1; };
}

}  // namespace granflux::app
