// SimulationRun (see simulation_run.hpp). Pressure: in a periodic box the isotropic virial pressure
// P A = N T + sum r.J / (2 t); between walls the normal component over the region the centres
// reach, p_xx A' = <sum m v_x^2> + sum x_ij J_x / t, which equals the wall pressure in a steady
// state.
#include "coupling/runs/simulation_run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <limits>

#include "core/error.hpp"
#include "core/file_header.hpp"
#include "core/scene_edit.hpp"
#include "coupling/runs/observables_file.hpp"
#include "coupling/runs/run_control.hpp"
#include "coupling/runs/run_paths.hpp"
#include "coupling/runs/run_setup.hpp"
#include "coupling/runs/simulation_file.hpp"
#include "particles/engine.hpp"
#include "particles/measurement.hpp"

namespace granflux {

StopReason stop_reason_of(int signal) {
  return signal == SIGINT    ? StopReason::Interrupted
         : signal == SIGTERM ? StopReason::Terminated
                             : StopReason::Signal;
}

void check_resume_scene(const Scene& stored, const Scene& scene, const std::string& path) {
  const std::string differs = dynamics_difference(stored, scene);
  if (!differs.empty())
    throw InputError(
        fmt::format("--resume {}: the checkpoint's scene differs in '{}' (only the budget, "
                    "simulation.collisions and simulation.time, may change on a resume)",
                    path, differs));
}

namespace {
double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
// This thread's CPU time: replicas share a process, so the process clock would count them all.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

namespace {
// Ranges that make no sense for a run, refused before anything runs.
void validate(const Scene& s) {
  if (s.N < 2)
    throw InputError(fmt::format(
        "scene: key 'system.N' = {} is too small for a simulation (allowed: >= 2)", s.N));
  if (s.Lx * s.Ly > 1e8)
    throw InputError(fmt::format(
        "scene: keys 'system.Lx' x 'system.Ly' = {:.3g} is too large an area for the event "
        "engine's cell grid (allowed: at most 1e8 square diameters)",
        s.Lx * s.Ly));
  const SimulationSpec& sim = s.simulation;
  if (sim.time > 0 && sim.sample_interval > sim.time)
    throw InputError(fmt::format(
        "scene: key 'simulation.sample_interval' = {} exceeds simulation.time = {} (allowed: "
        "at most the run's duration, or 0 = automatic)",
        sim.sample_interval, sim.time));
}
}  // namespace

SimulationRun::SimulationRun(const Scene& scene, bool check)
    : scene_((validate(scene), scene)),
      engine_(std::make_unique<Engine>(engine_config(scene, check))) {
  const double tau = engine_->mean_free_time(), dt = scene_.simulation.sample_interval;
  // A collision budget lasts about 2 collisions / N mean free times: a sample interval far beyond
  // it, or one the clock cannot resolve, would never reach a sample boundary.
  const double budget_time =
      2.0 * static_cast<double>(scene_.simulation.collisions) / scene_.N * tau;
  if (dt > 0 && scene_.simulation.time <= 0 && dt > 1000.0 * budget_time)
    throw InputError(fmt::format(
        "scene: key 'simulation.sample_interval' = {} exceeds the run: {} collisions last "
        "about {:.3g} time units (allowed: at most 1000 times that, or 0 = automatic)",
        dt, scene_.simulation.collisions, budget_time));
  if (dt > 0 && dt < 1e-6 * tau)
    throw InputError(fmt::format(
        "scene: key 'simulation.sample_interval' = {} is too short (allowed: at least 1e-6 "
        "mean free times = {:.3g}, or 0 = automatic)",
        dt, 1e-6 * tau));
  if (scene_.measure.enabled) {
    mc_ = std::make_unique<Control>();
    mc_->m = std::make_unique<Measurement>(measurement_config(scene_));
    // Drift-test windows of at least 500 mean free times (the scene fixes them, so a resume
    // agrees).
    const double sample = scene_.simulation.sample_interval > 0 ? scene_.simulation.sample_interval
                                                                : 20.0 * engine_->mean_free_time();
    mc_->drift = DriftTest(
        std::max(10, static_cast<int>(std::ceil(500.0 * engine_->mean_free_time() / sample))));
    mc_->last_time = engine_->time();
  }
  observers_ = make_run_observers(scene_, *engine_);
  for (auto& o : observers_) o->sample(*engine_);
}

SimulationRun::~SimulationRun() = default;

const Measurement* SimulationRun::measurement() const { return mc_ ? mc_->m.get() : nullptr; }

void SimulationRun::resume(const std::string& path) {
  const H5File in(path, H5File::Mode::Read);
  check_resume_scene(read_scene(in, path), scene_, path);
  if (in.exists("/replicas"))
    throw InputError(fmt::format("--resume {}: the file holds a replicated run", path));
  restore(in, path);
}

void SimulationRun::restore(const H5File& in, const std::string& path) {
  const Checkpoint c = read_checkpoint(in, path);
  engine_->restore(c.engine_state);
  chunk_ = c.intervals;
  for (auto& o : observers_) o->restore(in, path);
  if (mc_) {
    if (!c.has_measure)
      throw InputError(
          fmt::format("--resume {}: the run measured nothing, but the scene has [measure]", path));
    const MeasureCheckpoint& m = c.measure;
    mc_->measuring = m.measuring, mc_->warmup_end = m.warmup_end;
    mc_->last_kinetic_integral = m.last_kinetic_integral, mc_->last_time = m.last_time;
    mc_->info.method = m.warmup_method;
    mc_->drift.restore(m.drift_history);
    if (mc_->measuring) {
      mc_->m->restore(m.state);
      engine_->set_observer(mc_->m.get());
    }
  } else if (c.has_measure) {
    throw InputError(fmt::format(
        "--resume {}: the run measured profiles, but the scene has no [measure]", path));
  }
}

void SimulationRun::plan_in_mean_free_times(double warmup, double sample, int blocks,
                                            long min_collisions) {
  if (!mc_) throw InputError("plan_in_mean_free_times: the scene has no [measure] table");
  const double tau = engine_->mean_free_time();
  scene_ = edited(scene_, {{"measure.warmup", warmup * tau, ""},
                           {"simulation.sample_interval", sample * tau, ""},
                           {"simulation.collisions", std::numeric_limits<long>::max(), ""},
                           {"simulation.time", 0.0, ""}});
  block_limit_ = std::max(1, blocks);
  min_collisions_ = min_collisions;
}

double SimulationRun::sample_interval() const {
  // Measurements use shorter sample intervals: each is one block of the error analysis.
  return scene_.simulation.sample_interval > 0 ? scene_.simulation.sample_interval
                                               : (mc_ ? 20.0 : 100.0) * engine_->mean_free_time();
}

RunProgress SimulationRun::progress() const {
  RunProgress p;
  p.collisions = engine_->totals().collisions;
  p.collision_budget = scene_.simulation.collisions;
  p.time = engine_->time();
  p.time_end =
      scene_.simulation.time > 0 ? scene_.simulation.time : std::numeric_limits<double>::infinity();
  const double el = started_ ? wall_seconds() - wall0_ : 0.0;
  p.collisions_per_second = (p.collisions - coll0_) / std::max(el, 1e-9);
  return p;
}

bool SimulationRun::ended() const {
  const RunProgress p = progress();
  if (stop_reason_ != StopReason::Running || p.collisions >= p.collision_budget ||
      p.time >= p.time_end)
    return true;
  return block_limit_ > 0 && mc_->m->blocks().blocks() >= static_cast<size_t>(block_limit_) &&
         p.collisions >= min_collisions_;
}

bool SimulationRun::step() {
  if (ended()) return false;
  if (!started_) started_ = true, coll0_ = engine_->totals().collisions, wall0_ = wall_seconds();
  const double cpu0 = thread_cpu_seconds();
  struct AddCpu {  // on every way out of this interval
    double& total;
    double from;
    ~AddCpu() { total += thread_cpu_seconds() - from; }
  } add_cpu{cpu_, cpu0};
  ++chunk_;
  const RunProgress p = progress();
  double t_next = std::min(p.time_end, engine_->time() + sample_interval());
  if (mc_ && !mc_->measuring && !scene_.measure.warmup_auto &&
      engine_->time() < scene_.measure.warmup)
    t_next = std::min(t_next, scene_.measure.warmup);
  const double t_before = engine_->time();
  try {
    engine_->run(t_next, std::numeric_limits<long>::max());
  } catch (const ComputeError& e) {  // the dynamics cannot go on: keep what was measured, say why
    failure_ = e.what(), stop_reason_ = StopReason::Failed, mid_interval_ = true;
    return false;
  }
  if (engine_->interrupted()) {
    stop_reason_ = stop_reason_of(stop_ ? stop_->load() : 0), mid_interval_ = true;
    return false;
  }
  if (!(engine_->time() > t_before))
    throw ComputeError(
        fmt::format("the run makes no progress at t = {:.6g} (simulation.sample_interval = {:.3g} "
                    "is below the clock's resolution there)",
                    t_before, sample_interval()));
  for (auto& o : observers_) o->sample(*engine_);
  if (mc_ && !step_measurement()) stop_reason_ = StopReason::TargetReached;
  if (!checkpoint_path_.empty() && chunk_ % scene_.simulation.checkpoint_every == 0)
    write_checkpoint_file(checkpoint_path_, scene_,
                          [this](H5File& f) { write_checkpoint_group(f); });
  return !ended();
}

void SimulationRun::run(const std::atomic<int>* stop,
                        const std::function<void(const RunProgress&)>& progress_fn, long until) {
  stop_ = stop;
  engine_->set_stop_flag(stop, kStopGrace);
  while (chunk_ < until && step()) {
    if (stop && *stop) {
      stop_reason_ = stop_reason_of(*stop);
      break;
    }
    if (progress_fn) progress_fn(progress());
  }
  engine_->set_stop_flag(nullptr, 0.0);
  stop_ = nullptr;
}

// One sample interval of the measurement: warm-up test or a new block, and the accuracy target.
// Returns false when the target accuracy has been reached.
bool SimulationRun::step_measurement() {
  Control& mc = *mc_;
  const MeasureSpec& spec = scene_.measure;
  Engine& engine = *engine_;
  if (!mc.measuring) {
    const double integral = engine.totals().kinetic_time_integral,
                 dt = engine.time() - mc.last_time;
    const double mean = dt > 0 ? (integral - mc.last_kinetic_integral) / (dt * engine.size()) : 0.0;
    mc.last_kinetic_integral = integral, mc.last_time = engine.time();
    bool begin = false;
    if (!spec.warmup_auto) {
      begin = engine.time() >= spec.warmup;
      mc.info.method = WarmupMethod::Given;
    } else if (mc.drift.add(mean)) {
      begin = true;
      mc.info.method = WarmupMethod::DriftTest;
    } else if (2 * engine.totals().collisions >= scene_.simulation.collisions ||
               2 * engine.time() >= progress().time_end) {
      begin = true;
      mc.info.method = WarmupMethod::Forced;
      mc.warnings.push_back(
          fmt::format("no stationary state detected by the drift test in half the budget; "
                      "measuring from t = {:.6g} anyway",
                      engine.time()));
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
  if (spec.target != MeasureTarget::None && mc.m->blocks().blocks() >= 32 && chunk_ % 8 == 0) {
    mc.target = target_estimate(*mc.m, to_string(spec.target));
    const double rel = mc.target.error / std::max(std::abs(mc.target.value), 1e-300);
    if (mc.target.converged && rel < spec.target_rel_error) {
      mc.target_reached = true;
      return false;
    }
  }
  return true;
}

Checkpoint SimulationRun::checkpoint() const {
  Checkpoint c;
  c.engine_state = engine_->state();
  c.time = engine_->time();
  c.collisions = engine_->totals().collisions;
  c.intervals = chunk_;
  c.has_measure = mc_ != nullptr;
  if (mc_) {
    c.measure = {mc_->measuring,
                 mc_->warmup_end,
                 mc_->last_kinetic_integral,
                 mc_->last_time,
                 mc_->info.method,
                 mc_->drift.history(),
                 mc_->measuring ? mc_->m->state() : std::vector<double>{}};
  }
  return c;
}

void SimulationRun::write_checkpoint_group(H5File& f) const {
  write_checkpoint(f, checkpoint());
  for (const auto& o : observers_) o->checkpoint(f);
}

}  // namespace granflux
