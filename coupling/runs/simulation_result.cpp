// What a simulation reports: the summary record of `simulate --json` (global diagnostics from the
// engine totals, the measurement's target and checks) and the run file.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iterator>

#include "core/file_header.hpp"
#include "coupling/runs/observables_file.hpp"
#include "coupling/runs/run_control.hpp"
#include "coupling/runs/run_paths.hpp"
#include "coupling/runs/run_setup.hpp"
#include "coupling/runs/run_summary.hpp"
#include "coupling/runs/simulation_file.hpp"
#include "coupling/runs/simulation_run.hpp"
#include "particles/engine.hpp"
#include "particles/measurement.hpp"

namespace granflux {

SimulationResult SimulationRun::result() {
  SimulationResult r;
  r.stop = stop_reason_ == StopReason::Running ? StopReason::Finished : stop_reason_;
  r.stopped = to_string(r.stop);
  if (r.stop == StopReason::Failed)
    r.stopped += ": " + failure_;
  else if (mid_interval_)
    r.stopped += " within a sample interval";
  r.failure = failure_;
  r.resumable = !mid_interval_;
  if (mid_interval_)
    r.warnings.push_back(
        fmt::format("stopped inside a sample interval: the file holds what was measured up to the "
                    "last sample boundary and no /checkpoint{}",
                    checkpoint_path_.empty() ? ""
                                             : "; resume from " + checkpoint_path_ +
                                                   " (the last periodic checkpoint) if it exists"));
  const double cpu = cpu_;
  const Engine& e = *engine_;
  const auto& t = e.totals();
  const double T = e.time() > 0 ? e.time() : 1.0, Ly = scene_.Ly;
  const double NT = t.kinetic_time_integral / T;
  const double pressure =
      engine_->config().periodic_x
          ? (NT + t.virial / (2.0 * T)) / (scene_.Lx * Ly)
          : (t.vxx_time_integral / T + t.virial_xx / T) / ((scene_.Lx - 1.0) * Ly);
  const double E0 = e.initial_kinetic_energy(), gained = E0 + t.wall_energy[0] + t.wall_energy[1];
  const double residual =
      (e.recomputed_kinetic_energy() - (gained - t.collision_loss)) / (gained + t.collision_loss);
  ResultRecord& s = r.summary;
  s.add("stopped", r.stopped, "", "stopped");
  if (!r.failure.empty()) s.add("error", r.failure, "", "cause");
  const ResultValue values[] = {
      t.collisions,
      cpu,
      cpu > 0 ? (t.collisions - coll0_) / cpu : 0.0,
      e.time(),
      e.kinetic_energy() / scene_.N,
      NT / scene_.N,
      t.wall_energy[0] / (T * Ly),
      t.wall_energy[1] / (T * Ly),
      t.wall_momentum[0] / (T * Ly),
      t.wall_momentum[1] / (T * Ly),
      t.collision_loss / (T * Ly),
      pressure,
      residual,
      engine_->config().tc,
      t.elastic_tc_collisions,
  };
  static_assert(std::size(values) == std::size(kRunSummary));
  for (size_t i = 0; i < std::size(values); ++i)
    s.add(kRunSummary[i].name, values[i], kRunSummary[i].units, kRunSummary[i].description);
  s.add("seed", static_cast<long>(engine_->config().seed), "", "seed");
  if (!mc_) return r;
  Control& mc = *mc_;
  r.warnings.insert(r.warnings.begin(), mc.warnings.begin(), mc.warnings.end());
  mc.info.duration = mc.warmup_end;
  r.warmup = mc.info;
  if (mc.measuring && mc.m->blocks().blocks() > 0)
    r.profiles = analyse_measurement(*mc.m, {symmetric_driving(scene_), true});
  else
    r.warnings.push_back(fmt::format(
        "the run ended before the measurement began (warm-up {}); no /observables written",
        mc.measuring ? "done, no complete block" : "not finished"));
  const MeasureSpec& spec = scene_.measure;
  if (spec.target != MeasureTarget::None) {
    if (r.profiles) mc.target = target_estimate(*mc.m, to_string(spec.target));
    add_target_items(s, spec, mc.target, mc.target_reached);
  }
  if (r.profiles) add_measurement_items(s, *r.profiles, r.warmup, "warm-up duration");
  return r;
}

void SimulationRun::write_part(H5File& f, const SimulationResult& r) const {
  write_simulation(f, r.summary);
  for (const auto& o : observers_) o->write(f);
  if (r.profiles) write_observables(f, *r.profiles, scene_.measure, r.warmup);
  if (r.resumable)
    write_checkpoint_group(f);
  else if (mc_ && mc_->measuring)  // the blocks up to the last sample boundary
    f.write(run_paths::kMeasureState, mc_->m->state());
}

void SimulationRun::write(const std::string& path, const SimulationResult& r) const {
  {
    H5File f(path, H5File::Mode::Create);
    write_scene_and_program(f, scene_);
    write_simulation(f, r.summary);
    for (const auto& o : observers_) o->write(f);
    if (r.profiles) write_observables(f, *r.profiles, scene_.measure, r.warmup);
    if (r.resumable) write_checkpoint_group(f);
    f.commit();
  }
  std::error_code ec;  // the file holds the final checkpoint: the periodic one is no longer needed
  if (!checkpoint_path_.empty() && r.resumable) std::filesystem::remove(checkpoint_path_, ec);
}

RunData measure_in_memory(const Scene& s, double warmup, double sample, int blocks,
                          long min_collisions) {
  SimulationRun run(s);
  run.plan_in_mean_free_times(warmup, sample, blocks, min_collisions);
  run.run();
  RunData r;
  r.scene = s;
  r.measurement = std::make_shared<Measurement>(*run.measurement());
  r.profiles = analyse_measurement(*r.measurement, {symmetric_driving(s), false, true});
  return r;
}

}  // namespace granflux
