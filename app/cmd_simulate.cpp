// `granflux simulate SCENE.toml`: event-driven run with global diagnostics (time series in HDF5, a
// progress line on stderr, a summary on stdout). Checkpoints every few samples; SIGINT/SIGTERM stop
// after the current sample and keep everything; --resume continues a run bit for bit.
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "continuum/diagnostics.hpp"
#include "continuum/result_file.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "app/observables_output.hpp"
#include "coupling/run_setup.hpp"
#include "particles/engine.hpp"
#include "particles/measurement.hpp"
#include "particles/profiles.hpp"
#include "particles/warmup.hpp"

namespace granflux::app {

namespace {

std::atomic<int>& g_signal = interrupt_signal();
extern "C" void on_signal(int s) { g_signal = s; }


struct Series {
  std::vector<double> time, ke, collisions, wall_left, wall_right, loss, px, py;
  void sample(const Engine& e) {
    const auto& t = e.totals();
    double x, y;
    e.momentum(x, y);
    time.push_back(e.time());
    ke.push_back(e.kinetic_energy() / e.size());
    collisions.push_back(static_cast<double>(t.collisions));
    wall_left.push_back(t.wall_energy[0]);
    wall_right.push_back(t.wall_energy[1]);
    loss.push_back(t.collision_loss);
    px.push_back(x);
    py.push_back(y);
  }
  std::vector<std::pair<const char*, std::vector<double>*>> fields() {
    return {{"time", &time}, {"kinetic_energy_per_particle", &ke}, {"collisions", &collisions},
            {"wall_energy_left", &wall_left}, {"wall_energy_right", &wall_right}, {"collisional_loss", &loss},
            {"momentum_x", &px}, {"momentum_y", &py}};
  }
};

// The measurement side of a run: warm-up (given or detected), then observers attached and one block per
// sample interval, optionally until a target accuracy is reached.
struct MeasureControl {
  std::unique_ptr<Measurement> m;
  DriftTest drift;
  bool measuring = false;
  double warmup_end = 0, last_kinetic_integral = 0, last_time = 0;
  WarmupInfo info;
  BlockEstimate target;
  bool target_reached = false;
};

// Everything a resumed run needs, in one group: the engine state and the time series so far.
void write_checkpoint(H5File& f, const Engine& e, Series& series, const MeasureControl* mc) {
  f.write("/checkpoint/engine_state", e.state(), "", "granflux engine state (see Engine::state)");
  if (mc) {
    f.write("/checkpoint/measure/drift_history", mc->drift.history());
    f.write("/checkpoint/measure/control", {mc->measuring ? 1.0 : 0.0, mc->warmup_end, mc->last_kinetic_integral,
                                             mc->last_time});
    f.attr("/checkpoint/measure", "warmup_method", mc->info.method);
    if (mc->measuring) f.write("/checkpoint/measure/state", mc->m->state());
  }
  for (auto& [name, v] : series.fields()) f.write(std::string("/checkpoint/series/") + name, *v);
  f.attr("/checkpoint", "time", e.time());
  f.attr("/checkpoint", "collisions", e.totals().collisions);
}

void write_checkpoint_file(const std::string& path, const Scene& scene, const Engine& e, Series& series,
                           const MeasureControl* mc) {
  const std::string tmp = path + ".tmp";
  {
    H5File f(tmp, H5File::Mode::Create);
    write_scene_and_program(f, scene);
    write_checkpoint(f, e, series, mc);
  }
  std::filesystem::rename(tmp, path);  // atomic: a crash never leaves a half-written checkpoint
}

// One sample interval of the measurement: warm-up test or a new block, and the accuracy target. Returns
// false when the target accuracy has been reached.
bool step_measurement(MeasureControl& mc, const Scene& scene, Engine& engine, long max_coll, double t_end, long chunk) {
  const MeasureSpec& spec = scene.measure;
  if (!mc.measuring) {
    const double integral = engine.totals().kinetic_time_integral, dt = engine.time() - mc.last_time;
    const double mean = dt > 0 ? (integral - mc.last_kinetic_integral) / (dt * engine.size()) : 0.0;
    mc.last_kinetic_integral = integral, mc.last_time = engine.time();
    bool begin = false;
    if (!spec.warmup_auto) {
      begin = engine.time() >= spec.warmup;
      mc.info.method = "given";
    } else if (mc.drift.add(mean)) {
      begin = true;
      mc.info.method = "drift test";
    } else if (2 * engine.totals().collisions >= max_coll || 2 * engine.time() >= t_end) {
      begin = true;
      mc.info.method = "not detected (forced at half the budget)";
      fmt::print(stderr, "granflux simulate: warning: no stationary state detected by the drift test in half the "
                         "budget; measuring from t = {:.6g} anyway\n",
                 engine.time());
    }
    if (begin) {
      mc.measuring = true;
      mc.warmup_end = engine.time();
      mc.m->start(engine);
      engine.set_observer(mc.m.get());
    }
    return true;
  }
  mc.m->end_block(engine);
  if (spec.target != "none" && mc.m->blocks().blocks() >= 32 && chunk % 8 == 0) {
    mc.target = target_estimate(*mc.m, spec.target);
    const double rel = mc.target.error / std::max(std::abs(mc.target.value), 1e-300);
    if (mc.target.converged && rel < spec.target_rel_error) {
      mc.target_reached = true;
      return false;
    }
  }
  return true;
}

}  // namespace

std::atomic<int>& interrupt_signal() {
  static std::atomic<int> s{0};
  return s;
}
void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

// One simulation of a scene into `out`; `quiet` (sweeps) prints nothing. Returns the exit code and the
// summary in *summary.
int simulate_scene(const Scene& scene, const std::string& out, const SimulateArgs& a, nlohmann::json* summary) {
  EngineConfig cfg = engine_config(scene, a.check);
  Engine engine(cfg);
  Series series;
  std::unique_ptr<MeasureControl> mc;
  if (scene.measure.enabled) {
    mc = std::make_unique<MeasureControl>();
    mc->m = std::make_unique<Measurement>(measurement_config(scene));
    // Drift-test windows of at least 500 mean free times (the scene fixes them, so a resume agrees).
    const double sample = scene.simulation.sample_interval > 0 ? scene.simulation.sample_interval
                                                               : 20.0 * engine.mean_free_time();
    mc->drift = DriftTest(std::max(10, static_cast<int>(std::ceil(500.0 * engine.mean_free_time() / sample))));
  }
  if (!a.resume.empty()) {
    H5File in(a.resume, H5File::Mode::Read);
    if (!in.exists("/checkpoint/engine_state"))
      throw InputError(fmt::format("--resume {}: the file holds no /checkpoint group", a.resume));
    engine.restore(in.read("/checkpoint/engine_state"));
    for (auto& [name, v] : series.fields()) *v = in.read(std::string("/checkpoint/series/") + name);
    if (mc) {
      if (!in.exists("/checkpoint/measure/control"))
        throw InputError(fmt::format("--resume {}: the run measured nothing, but the scene has [measure]", a.resume));
      const std::vector<double> ctl = in.read("/checkpoint/measure/control");
      mc->measuring = ctl.at(0) > 0, mc->warmup_end = ctl.at(1), mc->last_kinetic_integral = ctl.at(2);
      mc->last_time = ctl.at(3);
      mc->info.method = in.read_attr_string("/checkpoint/measure", "warmup_method");
      mc->drift.restore(in.read("/checkpoint/measure/drift_history"));
      if (mc->measuring) {
        mc->m->restore(in.read("/checkpoint/measure/state"));
        engine.set_observer(mc->m.get());
      }
    } else if (in.exists("/checkpoint/measure/control")) {
      throw InputError(fmt::format("--resume {}: the run measured profiles, but the scene has no [measure]", a.resume));
    }
  } else {
    series.sample(engine);
  }
  const double t_end = scene.simulation.time > 0 ? scene.simulation.time : std::numeric_limits<double>::infinity();
  const long max_coll = scene.simulation.collisions;
  // Measurements use shorter sample intervals: each is one block of the error analysis.
  const double dt_sample = scene.simulation.sample_interval > 0 ? scene.simulation.sample_interval
                                                                : (mc ? 20.0 : 100.0) * engine.mean_free_time();
  if (mc && a.resume.empty()) mc->last_time = engine.time();
  const std::string checkpoint_path = out + ".checkpoint";

  install_interrupt_handlers();
  const bool tty = !a.quiet && isatty(STDERR_FILENO);
  const std::clock_t c0 = std::clock();
  const long coll0 = engine.totals().collisions;
  auto wall0 = std::chrono::steady_clock::now(), last_print = wall0;
  std::string stopped = "finished";
  // Stops are taken only at sample boundaries, so that a resumed run follows the same chunks as an
  // uninterrupted one and continues bit for bit.
  for (long chunk = 1; engine.totals().collisions < max_coll && engine.time() < t_end; ++chunk) {
    double t_next = std::min(t_end, engine.time() + dt_sample);
    if (mc && !mc->measuring && !scene.measure.warmup_auto && engine.time() < scene.measure.warmup)
      t_next = std::min(t_next, scene.measure.warmup);
    engine.run(t_next, std::numeric_limits<long>::max());
    series.sample(engine);
    if (mc && !step_measurement(*mc, scene, engine, max_coll, t_end, chunk)) stopped = "target accuracy reached";
    if (chunk % scene.simulation.checkpoint_every == 0)
      write_checkpoint_file(checkpoint_path, scene, engine, series, mc.get());
    if (stopped != "finished") break;
    if (g_signal) {
      stopped = g_signal == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)";
      break;
    }
    const auto now = std::chrono::steady_clock::now();
    if (!a.quiet && now - last_print > std::chrono::milliseconds(tty ? 200 : 5000)) {
      last_print = now;
      const double el = std::chrono::duration<double>(now - wall0).count();
      const double done = static_cast<double>(engine.totals().collisions) / max_coll;
      const double rate = (engine.totals().collisions - coll0) / std::max(el, 1e-9);
      const double eta = rate > 0 ? (max_coll - engine.totals().collisions) / rate : 0.0;
      if (tty) {
        const int w = 30, filled = static_cast<int>(w * std::min(done, 1.0));
        fmt::print(stderr, "\r[{}{}] {:5.1f}%  {:.3g} coll/s  t = {:.4g}  ETA {:.0f} s ", std::string(filled, '#'),
                   std::string(w - filled, '.'), 100 * done, rate, engine.time(), eta);
      } else {
        fmt::print(stderr, "granflux simulate: {:.1f}% collisions {} t = {:.6g} {:.3g} coll/s ETA {:.0f} s\n",
                   100 * done, engine.totals().collisions, engine.time(), rate, eta);
      }
    }
  }
  if (tty) fmt::print(stderr, "\n");
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  const auto& t = engine.totals();
  const double T = engine.time() > 0 ? engine.time() : 1.0;
  const double NT = t.kinetic_time_integral / T;
  // Periodic box: the isotropic virial pressure, P A = N T + sum r.J / (2 t). Between walls: the
  // normal component over the region the centres reach, p_xx A' = <sum m v_x^2> + sum x_ij J_x / t,
  // which equals the wall pressure in a steady state.
  const double pressure = cfg.periodic_x ? (NT + t.virial / (2.0 * T)) / (scene.Lx * scene.Ly)
                                         : (t.vxx_time_integral / T + t.virial_xx / T) / ((scene.Lx - 1.0) * scene.Ly);
  const double E0 = engine.initial_kinetic_energy();
  const double residual = (engine.recomputed_kinetic_energy() - (E0 + t.wall_energy[0] + t.wall_energy[1] -
                                                                  t.collision_loss)) /
                          (E0 + t.wall_energy[0] + t.wall_energy[1] + t.collision_loss);

  nlohmann::json j;
  j["stopped"] = stopped;
  j["collisions"] = t.collisions;
  j["cpu_seconds"] = cpu;
  j["collisions_per_second"] = cpu > 0 ? (t.collisions - coll0) / cpu : 0.0;
  j["time"] = engine.time();
  j["kinetic_energy_per_particle"] = engine.kinetic_energy() / scene.N;
  j["mean_kinetic_energy_per_particle"] = NT / scene.N;
  j["wall_power_left"] = t.wall_energy[0] / (T * scene.Ly);
  j["wall_power_right"] = t.wall_energy[1] / (T * scene.Ly);
  j["wall_pressure_left"] = t.wall_momentum[0] / (T * scene.Ly);
  j["wall_pressure_right"] = t.wall_momentum[1] / (T * scene.Ly);
  j["collisional_loss_rate"] = t.collision_loss / (T * scene.Ly);
  j["pressure"] = pressure;
  j["energy_bookkeeping_residual"] = residual;
  j["tc"] = cfg.tc;
  j["tc_elastic_collisions"] = t.elastic_tc_collisions;
  j["seed"] = cfg.seed;
  std::optional<MeasuredProfiles> measured;
  {
    H5File f(out, H5File::Mode::Create);
    write_scene_and_program(f, scene);
    const std::string g = "/simulation/timeseries";
    f.write(g + "/time", series.time, "a / v0");
    f.write(g + "/kinetic_energy_per_particle", series.ke, "m v0^2");
    f.write(g + "/collisions", series.collisions, "1");
    f.write(g + "/wall_energy_left", series.wall_left, "m v0^2", "energy delivered by the left wall so far");
    f.write(g + "/wall_energy_right", series.wall_right, "m v0^2", "energy delivered by the right wall so far");
    f.write(g + "/collisional_loss", series.loss, "m v0^2", "energy lost in collisions so far");
    f.write(g + "/momentum_x", series.px, "m v0");
    f.write(g + "/momentum_y", series.py, "m v0");
    f.group("/simulation");
    f.attr("/simulation", "summary", j.dump());
    f.attr("/simulation", "stopped", stopped);
    f.attr("/simulation", "pressure", pressure);
    f.attr("/simulation", "collisions", t.collisions);
    f.attr("/simulation", "tc", cfg.tc);
    if (mc) {
      mc->info.duration = mc->warmup_end;
      if (mc->measuring && mc->m->blocks().blocks() > 0) {
        measured = analyse_measurement(*mc->m, {symmetric_driving(scene), true});
        write_observables(f, *measured, scene.measure, mc->info);
      } else {
        fmt::print(stderr, "granflux simulate: warning: the run ended before the measurement began (warm-up {}); "
                           "no /observables written\n",
                   mc->measuring ? "done, no complete block" : "not finished");
      }
    }
    write_checkpoint(f, engine, series, mc.get());
  }
  if (mc && scene.measure.target != "none") {
    if (measured) mc->target = target_estimate(*mc->m, scene.measure.target);
    j["target"] = scene.measure.target;
    j["target_rel_error"] = scene.measure.target_rel_error;
    j["target_value"] = mc->target.value;
    j["target_error"] = mc->target.error;
    j["reached_rel_error"] = mc->target.error / std::max(std::abs(mc->target.value), 1e-300);
    j["target_reached"] = mc->target_reached;
  }
  if (measured) {
    j["measure_blocks"] = measured->blocks;
    j["warmup"] = mc->info.method;
    j["warmup_duration"] = mc->info.duration;
    for (const auto& c : measured->checks) j["checks"][c.name] = {{"pass", c.pass}, {"max_abs_z", c.max_abs_z}};
  }
  std::error_code ec;
  std::filesystem::remove(checkpoint_path, ec);  // the result file holds the final checkpoint
  if (summary) *summary = j;
  if (a.quiet) {
  } else if (a.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("scene {}: N = {}, Lx = {}, Ly = {}, alpha = {}, phi0 = {:.4f}; {}\n", scene.path, scene.N, scene.Lx,
               scene.Ly, scene.alpha, scene.phi0(), stopped);
    fmt::print("  collisions            {} in {:.2f} s CPU ({:.3g} per second)\n", t.collisions, cpu,
               j["collisions_per_second"].get<double>());
    fmt::print("  time                  {:.6g}\n", engine.time());
    fmt::print("  T (now / run mean)    {:.6g} / {:.6g}\n", engine.kinetic_energy() / scene.N, NT / scene.N);
    fmt::print("  wall power L / R      {:.6g} / {:.6g} per length\n", j["wall_power_left"].get<double>(),
               j["wall_power_right"].get<double>());
    fmt::print("  collisional loss      {:.6g} per length and time\n", j["collisional_loss_rate"].get<double>());
    fmt::print("  pressure (virial)     {:.6g}\n", pressure);
    fmt::print("  energy bookkeeping    {:.2e} (relative)\n", residual);
    if (measured) print_measurement_table(*measured, mc->info);
    if (mc && scene.measure.target != "none")
      fmt::print("  target {}: {:.6g} ± {:.2g} (relative {:.3g}, asked {:.3g}) {}, at {} collisions, {:.2f} s CPU\n",
                 scene.measure.target, mc->target.value, mc->target.error, j["reached_rel_error"].get<double>(),
                 scene.measure.target_rel_error, mc->target_reached ? "reached" : "NOT reached", t.collisions, cpu);
  }
  if (!a.quiet) fmt::print(stderr, "granflux simulate: wrote {}\n", out);
  return g_signal ? 130 : 0;
}


namespace {
int run_simulate(const SimulateArgs& a) {
  const Scene scene = load_scene(a.scene, a.sets);
  const std::string out = a.output.empty() ? std::filesystem::path(a.scene).stem().string() + "_run.h5" : a.output;
  return simulate_scene(scene, out, a, nullptr);
}
}  // namespace

std::function<int()> add_simulate(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  auto* cmd = app.add_subcommand("simulate", "Event-driven simulation of the scene's disks");
  cmd->add_option("SCENE", args->scene, "Scene file (TOML)")->required();
  cmd->add_option("-o,--output", args->output, "HDF5 result file (default: <scene name>_run.h5)");
  cmd->add_option("--set", args->sets, "Override a scene value, KEY=VALUE with a dotted key (repeatable)");
  cmd->add_flag("--check", args->check, "Check overlaps after every collision and the energy bookkeeping");
  cmd->add_option("--resume", args->resume, "Continue the run saved in this file (its /checkpoint group)");
  cmd->add_flag("--json", args->json, "Print the summary as one JSON object on stdout");
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    return run_simulate(*args);
  };
}

}  // namespace granflux::app
