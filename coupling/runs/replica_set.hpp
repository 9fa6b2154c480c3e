// Independent replicas of one scene (other seeds, each with its own warm-up) run as one
// measurement: on threads in this process and over MPI ranks (coupling/ranks.hpp). They run in
// legs between synchronisation points (every 8 sample intervals with a pooled accuracy target,
// and at every periodic checkpoint); each replica is deterministic, and every decision is taken
// from all replicas in index order, so the same scene, seed and replica count give the same bits
// on any number of threads and ranks. The run file is written by replica_file.hpp.
#pragma once
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "coupling/runs/simulation_run.hpp"

namespace granflux {

class Ranks;
class ReplicaCheckpoints;
struct ReplicaPart;

// Replica k's seed: k = 0 keeps simulation.seed (one replica is the plain run); k >= 1 takes
// (seed + k * 0x9E3779B97F4A7C15) mod 2^63.
unsigned long replica_seed(unsigned long seed, long k);
// The scene replica k runs: its seed, one replica, and no accuracy target of its own (the pooled
// target stops all replicas).
Scene replica_scene(const Scene& scene, long k);

struct ReplicaOptions {
  int threads = 0;               // 0: one per replica on this rank, at most the machine's cores
  bool check = false;            // overlap and bookkeeping checks after every event
  const Ranks* ranks = nullptr;  // null: this process alone
  std::string checkpoint_path;   // the periodic checkpoint file of all replicas ("" = none)
};

class ReplicaSet {
 public:
  ReplicaSet(const Scene& scene, ReplicaOptions options);
  ~ReplicaSet();
  ReplicaSet(const ReplicaSet&) = delete;
  ReplicaSet& operator=(const ReplicaSet&) = delete;

  // Continues every replica from a replicated run file or its checkpoint file (InputError when it
  // does not fit).
  void resume(const std::string& path);
  // Runs all replicas to their end, to the pooled accuracy target, or until *stop is non-zero
  // (then each replica stops at its next sample boundary). progress (this rank's replicas
  // together) is called from the calling thread about 5 times a second.
  void run(const std::atomic<int>* stop, const std::function<void(const RunProgress&)>& progress);
  // Gathers every replica on the root rank, which pools them and writes the run file; returns the
  // pooled result there (elsewhere: the result of this rank's replicas, not written).
  SimulationResult write(const std::string& path);

 private:
  struct Replica;
  // This rank's running replicas until `leg_end` sample intervals, on the thread pool.
  void run_leg(const std::atomic<int>* stop,
               const std::function<void(const RunProgress&)>& progress, long leg_end);
  RunProgress progress() const;
  size_t thread_count() const;
  bool pooled_target_reached();
  std::vector<ReplicaPart> checkpoint_parts();
  // Over ranks: takes every replica's checkpoint now; the root writes the file behind the run.
  void write_checkpoint();
  std::vector<unsigned char> checkpoint_image(Replica& r);
  const Ranks& ranks() const;

  Scene scene_;
  ReplicaOptions options_;
  std::vector<std::unique_ptr<Replica>> local_;  // this rank's replicas, by index
  StopReason stop_ = StopReason::Running;
  double wall_seconds_ = 0, wall0_ = 0;
  std::unique_ptr<ReplicaCheckpoints> checkpoints_;
  long collisions0_ = 0;
};

}  // namespace granflux
