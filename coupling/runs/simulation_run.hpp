// One simulation of a scene as a library object: it owns the engine, the observers the scene's
// [measure] table asks for, the warm-up and measurement control, the run observers (the time
// series, run_observer.hpp) and the checkpoints. It runs in sample intervals; a stop request is
// taken at a sample boundary, so that a resumed run follows the same intervals as an uninterrupted
// one and continues bit for bit.
#pragma once
#include <atomic>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/block_average.hpp"
#include "core/result_record.hpp"
#include "coupling/runs/checkpoint.hpp"
#include "coupling/runs/run_data.hpp"
#include "coupling/runs/run_observer.hpp"
#include "particles/profiles.hpp"

namespace granflux {

class Engine;
class Measurement;

struct RunProgress {
  long collisions = 0, collision_budget = 0;
  double time = 0, time_end = 0;     // time_end: infinity without a time limit
  double collisions_per_second = 0;  // wall clock, since this process started the run
  double fraction() const {
    return collision_budget > 0 ? static_cast<double>(collisions) / collision_budget : 0;
  }
};

using ProgressFunction = std::function<void(const RunProgress&)>;
// Runs a simulation (one run or replicas) until its end or until *stop is non-zero.
using RunFunction = std::function<void(const std::atomic<int>* stop, const ProgressFunction&)>;

// Why a run ended; its text (`simulate --json` "stopped") adds " within a sample interval" to a
// signal that the interval did not answer in time, and the cause to a failure.
enum class StopReason { Running, Finished, TargetReached, Interrupted, Terminated, Signal, Failed };
template <>
struct ChoiceNames<StopReason> {
  static constexpr std::array<std::pair<StopReason, const char*>, 7> table{
      {{StopReason::Running, "running"},
       {StopReason::Finished, "finished"},
       {StopReason::TargetReached, "target accuracy reached"},
       {StopReason::Interrupted, "interrupted (SIGINT)"},
       {StopReason::Terminated, "terminated (SIGTERM)"},
       {StopReason::Signal, "stopped"},
       {StopReason::Failed, "failed"}}};
};

struct SimulationResult {
  StopReason stop = StopReason::Finished;
  std::string stopped;    // its text
  std::string failure;    // the cause when the dynamics could not go on (exit 1), else empty
  bool resumable = true;  // the file's /checkpoint continues the run bit for bit
  ResultRecord summary;   // the numbers of `simulate --json`
  std::optional<MeasuredProfiles> profiles;  // when a measurement with at least one block was made
  WarmupInfo warmup;
  std::vector<std::string> warnings;  // one line each
};

// The stop reason a signal number gives (SIGINT, SIGTERM, else Signal).
StopReason stop_reason_of(int signal);
// Refuses (InputError naming path) a checkpoint whose scene differs from `scene` in what the
// dynamics depend on.
void check_resume_scene(const Scene& stored, const Scene& scene, const std::string& path);

class SimulationRun {
 public:
  // check: overlap and bookkeeping checks after every event (also simulation.check).
  explicit SimulationRun(const Scene& scene, bool check = false);
  ~SimulationRun();
  SimulationRun(const SimulationRun&) = delete;
  SimulationRun& operator=(const SimulationRun&) = delete;

  // Continues the run saved in `path` (its /checkpoint). Throws InputError when it does not fit.
  void resume(const std::string& path);
  // Continues from the /checkpoint group of `in` (whose scene the caller has checked), named
  // origin in messages.
  void restore(const H5File& in, const std::string& origin);
  // Writes a checkpoint file there every simulation.checkpoint_every samples; removed by write().
  void set_checkpoint_path(std::string path) { checkpoint_path_ = std::move(path); }
  // Measures after `warmup` mean free times in sample intervals of `sample` mean free times and
  // ends after `blocks` blocks and at least `min_collisions` collisions (tests, benchmarks).
  void plan_in_mean_free_times(double warmup, double sample, int blocks, long min_collisions = 0);

  // One sample interval; false once the run has ended (budget, time limit, target accuracy).
  bool step();
  // Steps until the end or until *stop is non-zero (a signal number: SIGINT, SIGTERM), checked at
  // every sample boundary; progress is called after every sample. A stop request that the current
  // sample interval does not answer within kStopGrace seconds ends the run inside the interval
  // (then the result has no /checkpoint, and the periodic checkpoint file is kept for a resume).
  static constexpr double kStopGrace = 3.0;
  // Ends also once `until` sample intervals have been run (replica_set.hpp runs in such legs).
  void run(const std::atomic<int>* stop = nullptr,
           const std::function<void(const RunProgress&)>& progress = {},
           long until = std::numeric_limits<long>::max());
  bool ended() const;
  long intervals() const { return chunk_; }  // sample intervals run, counted over resumes
  // Ends a run that is still running for this reason (replicas: the pooled target, a signal that
  // reached another rank).
  void end_with(StopReason reason) {
    if (stop_reason_ == StopReason::Running) stop_reason_ = reason;
  }
  // Stopped inside a sample interval (a failure, a signal not answered in time): no checkpoint.
  bool mid_interval() const { return mid_interval_; }
  bool failed() const { return stop_reason_ == StopReason::Failed; }
  RunProgress progress() const;

  // Analyses the measurement and collects the summary.
  SimulationResult result();
  // The run file: header, /simulation, /observables (if measured) and the final /checkpoint.
  void write(const std::string& path, const SimulationResult& r) const;
  // A replica's part of a run file: /simulation, the run observers' groups, its own /observables,
  // and /checkpoint when the run can be resumed, else only the measurement's blocks
  // (/checkpoint/measure/state).
  void write_part(H5File& f, const SimulationResult& r) const;
  // The present checkpoint alone (for the periodic checkpoint file of replicas).
  void write_checkpoint_group(H5File& f) const;  // engine, measurement and every observer

  const Scene& scene() const { return scene_; }
  const Engine& engine() const { return *engine_; }
  const Measurement* measurement() const;
  const std::vector<std::unique_ptr<RunObserver>>& observers() const { return observers_; }

 private:
  struct Control;  // the measurement side (run_control.hpp)
  bool step_measurement();
  Checkpoint checkpoint() const;
  double sample_interval() const;

  Scene scene_;
  std::unique_ptr<Engine> engine_;
  std::unique_ptr<Control> mc_;  // null without [measure]
  std::vector<std::unique_ptr<RunObserver>> observers_;
  std::string checkpoint_path_, failure_;
  StopReason stop_reason_ = StopReason::Running;
  const std::atomic<int>* stop_ = nullptr;
  bool mid_interval_ = false;
  long chunk_ = 0, coll0_ = 0, min_collisions_ = 0;
  int block_limit_ = 0;
  bool started_ = false;
  double cpu_ = 0;  // CPU seconds of the threads that ran step()
  double wall0_ = 0;
};

// A run made in memory and read like a run file (tests, benchmarks): see plan_in_mean_free_times.
RunData measure_in_memory(const Scene& s, double warmup, double sample, int blocks,
                          long min_collisions = 0);

}  // namespace granflux
