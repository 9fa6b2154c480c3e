// `granflux simulate SCENE.toml`: event-driven run with global diagnostics (time series in HDF5, a
// progress line on stderr, a summary on stdout). Checkpoints every few samples; SIGINT/SIGTERM stop
// after the current sample and keep everything; --resume continues a run bit for bit.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "core/scene_edit.hpp"
#include "coupling/ranks.hpp"
#include "coupling/runs/observables_file.hpp"
#include "coupling/workflows.hpp"

namespace granflux::app {

namespace {

struct SimulateArgs {
  std::string scene, output, resume, snapshots;
  std::vector<std::string> sets;
  long replicas = 0;  // 0: the scene's simulation.replicas
  int threads = 0;
  bool json = false, check = false;
};

// A bar on a terminal (5 per second), a line every 5 s otherwise.
class ProgressLine {
 public:
  ProgressLine() : tty_(isatty(STDERR_FILENO)) {}
  ~ProgressLine() {
    if (tty_ && printed_) fmt::print(stderr, "\n");
  }
  void operator()(const RunProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(tty_ ? 200 : 5000)) return;
    last_ = now, printed_ = true;
    const double done = p.fraction(), rate = p.collisions_per_second;
    const double eta = rate > 0 ? (p.collision_budget - p.collisions) / rate : 0.0;
    if (tty_) {
      const int w = 30, filled = static_cast<int>(w * std::min(done, 1.0));
      fmt::print(stderr, "\r[{}{}] {:5.1f}%  {:.3g} coll/s  t = {:.4g}  ETA {:.0f} s ",
                 std::string(filled, '#'), std::string(w - filled, '.'), 100 * done, rate, p.time,
                 eta);
    } else {
      fmt::print(stderr,
                 "granflux simulate: {:.1f}% collisions {} t = {:.6g} {:.3g} coll/s ETA {:.0f} s\n",
                 100 * done, p.collisions, p.time, rate, eta);
    }
  }

 private:
  bool tty_, printed_ = false;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

int run_simulate(const SimulateArgs& a) {
  std::vector<SceneEdit> edits = parse_assignments(a.sets);
  if (!a.snapshots.empty()) edits.push_back({"simulation.snapshot_file", a.snapshots, ""});
  if (a.replicas != 0) edits.push_back({"simulation.replicas", a.replicas, ""});
  const Scene scene = load_scene_with(a.scene, edits);
  const std::string out = a.output.empty() ? default_output(a.scene, "_run.h5") : a.output;
  const bool root = Ranks::world().is_root();
  const SimulationResult r = simulate_to_file(
      scene, {out, {a.scene}, a.resume, a.check, a.threads, true}, [root](const RunFunction& run) {
        install_interrupt_handlers();
        ProgressLine line;
        run(&interrupt_signal(), root ? ProgressFunction(std::ref(line)) : ProgressFunction());
      });
  if (!root) return r.failure.empty() ? (interrupt_signal() ? 130 : 0) : 1;
  for (const auto& w : r.warnings) fmt::print(stderr, "granflux simulate: warning: {}\n", w);
  if (!a.json) {
    fmt::print("scene {}: N = {}, Lx = {}, Ly = {}, alpha = {}, phi0 = {:.4f}; {}\n", scene.path,
               scene.N, scene.Lx, scene.Ly, scene.alpha, scene.phi0(), r.stopped);
    if (r.profiles) fmt::print("{}", measurement_table(*r.profiles, r.warmup));
  }
  print_record(r.summary, a.json);
  fmt::print(stderr, "granflux simulate: wrote {}\n", out);
  if (!r.failure.empty()) {
    fmt::print(stderr, "granflux: failed: {}\n", r.failure);
    return 1;
  }
  return interrupt_signal() ? 130 : 0;
}

}  // namespace

std::function<int()> add_simulate(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  auto* cmd = app.add_subcommand("simulate", "Event-driven simulation of the scene's disks");
  cmd->add_option("SCENE", args->scene, "Scene file (TOML)")->required();
  cmd->add_option("-o,--output", args->output, "HDF5 result file (default: <scene name>_run.h5)");
  cmd->add_option("--set", args->sets,
                  "Override a scene value, KEY=VALUE with a dotted key (repeatable)");
  cmd->add_option("--replicas", args->replicas,
                  "Independent replicas (other seeds) pooled into one run (simulation.replicas)")
      ->check(CLI::Range(1L, 4096L));
  cmd->add_option("--threads", args->threads,
                  "Threads for the replicas (default: one per replica, at most the cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--check", args->check,
                "Check overlaps after every collision and the energy bookkeeping");
  cmd->add_option("--resume", args->resume,
                  "Continue the run saved in this file (its /checkpoint group)");
  cmd->add_option(
      "--snapshots", args->snapshots,
      "Write the snapshots (simulation.snapshot_every) into this H5MD file, not the run file");
  cmd->add_flag("--json", args->json, "Print the summary as one JSON object on stdout");
  cmd->footer(
      "Examples:\n  granflux simulate examples/fig2.toml -o fig2_run.h5\n"
      "  granflux simulate examples/fig2.toml -o fig2_run.h5 --resume fig2_run.h5.checkpoint "
      "--set simulation.collisions=8000000\n"
      "  granflux simulate examples/fig2.toml -o fig2_run.h5 --replicas 2 --threads 2\n"
      "  mpirun -n 2 granflux simulate examples/fig2.toml -o fig2_run.h5 --replicas 4");
  return [cmd, args]() -> int { return cmd->parsed() ? run_simulate(*args) : -1; };
}

}  // namespace granflux::app
