// ReplicaSet (see replica_set.hpp): legs of sample intervals on a pool of threads, the
// synchronisation points between them (stop requests, the pooled target, periodic checkpoints)
// over all ranks.
#include "coupling/runs/replica_set.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <mutex>
#include <thread>

#include "core/error.hpp"
#include "core/file_header.hpp"
#include "core/scene_edit.hpp"
#include "coupling/ranks.hpp"
#include "coupling/runs/replica_checkpoints.hpp"
#include "coupling/runs/replica_file.hpp"
#include "coupling/runs/run_paths.hpp"
#include "particles/measurement.hpp"
#include "particles/profiles.hpp"

namespace granflux {

unsigned long replica_seed(unsigned long seed, long k) {
  if (k == 0) return seed;
  const unsigned long long mixed = static_cast<unsigned long long>(seed) +
                                   static_cast<unsigned long long>(k) * 0x9E3779B97F4A7C15ULL;
  return static_cast<unsigned long>(mixed & 0x7FFFFFFFFFFFFFFFULL);
}

Scene replica_scene(const Scene& scene, long k) {
  std::vector<SceneEdit> e = {
      {"simulation.seed", static_cast<long>(replica_seed(scene.simulation.seed, k)), ""},
      {"simulation.replicas", 1L, ""}};
  if (scene.measure.enabled && scene.measure.target != MeasureTarget::None)
    e.push_back({"measure.target", std::string("none"), ""});
  return edited(scene, e);
}

struct ReplicaSet::Replica {
  long index = 0;
  size_t position = 0;  // in local_
  std::unique_ptr<SimulationRun> run;
  std::vector<unsigned char> failed_part;  // a replica that had failed before a resume: its part
  std::atomic<long> collisions{0};
  std::atomic<double> time{0};
  bool live() const { return failed_part.empty() && !run->ended(); }
};

namespace {
void validate(const Scene& s) {
  const long R = s.simulation.replicas;
  if (R > 1 && s.simulation.snapshot_every > 0)
    throw InputError(fmt::format(
        "scene: key 'simulation.snapshot_every' = {} with simulation.replicas = {}: snapshots are "
        "taken by single runs (allowed: snapshot_every = 0 or replicas = 1)",
        s.simulation.snapshot_every, R));
  if (R > 1 && s.measure.enabled && !s.measure.histogram_stripes.empty() &&
      !(s.measure.histogram_vmax > 0))
    throw InputError(fmt::format(
        "scene: key 'measure.histogram_vmax' = 0 (automatic) with simulation.replicas = {}: "
        "replicas pool their histograms only on common bins (allowed: a speed > 0, e.g. 6 "
        "sqrt(T) of a single run)",
        R));
}
std::vector<unsigned char> doubles_as_bytes(const std::vector<double>& v) {
  std::vector<unsigned char> b(v.size() * sizeof(double));
  if (!v.empty()) std::memcpy(b.data(), v.data(), b.size());
  return b;
}
std::vector<double> bytes_as_doubles(const std::vector<unsigned char>& b) {
  std::vector<double> v(b.size() / sizeof(double));
  if (!v.empty()) std::memcpy(v.data(), b.data(), v.size() * sizeof(double));
  return v;
}
// The pooled target is checked at every 8th sample interval up to 512, then at every 16th up to
// 1024, every 32nd up to 2048, ...: a check makes every rank wait for the slowest replica, and the
// run goes on past the check that stops it by at most 1/64 of its length. A function of the round
// alone, so a resumed run checks where an uninterrupted one does.
long next_target_check(long round) {
  auto period = [](long r) {
    long p = 8;
    while (r >= 64 * p) p *= 2;
    return p;
  };
  long next = (round / period(round) + 1) * period(round);
  while (next % period(next) != 0) next = (next / period(next) + 1) * period(next);
  return next;
}

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

const Ranks& ReplicaSet::ranks() const { return options_.ranks ? *options_.ranks : Ranks::alone(); }

ReplicaSet::ReplicaSet(const Scene& scene, ReplicaOptions options)
    : scene_((validate(scene), scene)), options_(std::move(options)) {
  const int rank = ranks().rank(), size = ranks().size();
  for (long k = rank; k < scene_.simulation.replicas; k += size) {
    auto r = std::make_unique<Replica>();
    r->index = k;
    r->position = local_.size();
    r->run = std::make_unique<SimulationRun>(replica_scene(scene_, k), options_.check);
    local_.push_back(std::move(r));
  }
}

ReplicaSet::~ReplicaSet() = default;

void ReplicaSet::resume(const std::string& path) {
  const H5File in(path, H5File::Mode::Read);
  check_resume_scene(read_scene(in, path), scene_, path);
  if (!in.exists(replica_paths::kReplicas))
    throw InputError(fmt::format("--resume {}: the file holds no /replicas group", path));
  for (auto& r : local_) {
    const std::string g = replica_paths::group(r->index),
                      origin = fmt::format("{} (replica {})", path, r->index);
    H5File part(origin, H5File::Mode::Memory);
    if (in.exists(g + run_paths::kEngineState)) {
      part.copy_from(in, g + run_paths::kCheckpoint, run_paths::kCheckpoint);
      r->run->restore(part, origin);
    } else if (in.has_attr(g, "failure")) {  // stays failed, with its summary
      part.copy_from(in, g + run_paths::kSimulation, run_paths::kSimulation);
      r->failed_part = part.image();
    } else {
      throw InputError(fmt::format(
          "--resume {}: replica {} has no checkpoint (it stopped inside a sample interval); "
          "resume from the periodic checkpoint file, if it exists",
          path, r->index));
    }
  }
}

RunProgress ReplicaSet::progress() const {
  RunProgress p;
  p.time = std::numeric_limits<double>::infinity();
  p.time_end =
      scene_.simulation.time > 0 ? scene_.simulation.time : std::numeric_limits<double>::infinity();
  for (const auto& r : local_) {
    p.collisions += r->collisions;
    p.collision_budget = p.collision_budget > LONG_MAX - scene_.simulation.collisions
                             ? LONG_MAX
                             : p.collision_budget + scene_.simulation.collisions;
    p.time = std::min<double>(p.time, r->time);
  }
  if (local_.empty()) p.time = 0;
  p.collisions_per_second = (p.collisions - collisions0_) / std::max(now_seconds() - wall0_, 1e-9);
  return p;
}

size_t ReplicaSet::thread_count() const {
  return options_.threads > 0 ? static_cast<size_t>(options_.threads)
                              : std::max(1u, std::thread::hardware_concurrency());
}

void ReplicaSet::run_leg(const std::atomic<int>* stop,
                         const std::function<void(const RunProgress&)>& progress_fn, long leg_end) {
  std::vector<Replica*> live;
  for (auto& r : local_)
    if (r->live() && r->run->intervals() < leg_end) live.push_back(r.get());
  const int threads = static_cast<int>(std::min(thread_count(), live.size()));
  std::atomic<size_t> next{0};
  std::mutex mu;
  std::condition_variable cv;
  int running = threads;
  std::exception_ptr failure;
  const long every = scene_.simulation.checkpoint_every;
  auto work = [&] {
    for (size_t i; (i = next++) < live.size();) {
      Replica& r = *live[i];
      try {
        const auto progress = [&r](const RunProgress& p) {
          r.collisions = p.collisions;
          r.time = p.time;
        };
        if (!checkpoints_ || ranks().active()) {
          r.run->run(stop, progress, leg_end);
          continue;
        }
        // Checkpoints behind the run: this replica hands in each checkpoint round it reaches.
        while (!r.run->ended() && r.run->intervals() < leg_end && !(stop && *stop)) {
          const long until = std::min(leg_end, (r.run->intervals() / every + 1) * every);
          r.run->run(stop, progress, until);
          if (r.run->intervals() == until && until % every == 0 && !r.run->mid_interval())
            checkpoints_->hand_in(r.position, until, checkpoint_image(r));
        }
        // A run stopped inside an interval by a signal has no state to continue from.
        if (r.run->ended() && (!r.run->mid_interval() || r.run->failed()))
          checkpoints_->hand_in_last(r.position, r.run->intervals(), checkpoint_image(r));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mu);
        if (!failure) failure = std::current_exception();
      }
    }
    const std::lock_guard<std::mutex> lock(mu);
    --running;
    cv.notify_all();
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  {  // a rank without a replica to run goes straight to the collective below
    std::unique_lock<std::mutex> lock(mu);
    while (running > 0) {
      cv.wait_for(lock, std::chrono::milliseconds(200));
      if (running > 0 && progress_fn) {
        lock.unlock();
        progress_fn(progress());
        lock.lock();
      }
    }
  }
  for (auto& t : pool) t.join();
  for (Replica* r : live) {
    const RunProgress p = r->run->progress();
    r->collisions = p.collisions, r->time = p.time;
  }
  // Every rank learns of a failure, so that none waits at the next synchronisation for ever.
  if (ranks().max(failure ? 1 : 0) > 0) {
    if (failure) std::rethrow_exception(failure);
    throw ComputeError("a replica failed on another rank (its message is printed there)");
  }
}

void ReplicaSet::run(const std::atomic<int>* stop,
                     const std::function<void(const RunProgress&)>& progress_fn) {
  const Ranks& rk = ranks();
  const SimulationSpec& sim = scene_.simulation;
  const bool target = scene_.measure.enabled && scene_.measure.target != MeasureTarget::None;
  // Over ranks the checkpoint is a synchronisation point; on threads it is taken behind the run.
  const bool checkpoints = !options_.checkpoint_path.empty() && rk.active();
  if (!options_.checkpoint_path.empty() && !checkpoints_) {
    std::vector<long> indices, starts;
    for (const auto& r : local_) indices.push_back(r->index), starts.push_back(r->run->intervals());
    checkpoints_ = std::make_unique<ReplicaCheckpoints>(options_.checkpoint_path, scene_,
                                                        std::move(indices), std::move(starts));
    if (!rk.active())
      for (auto& r : local_)
        if (!r->failed_part.empty()) checkpoints_->hand_in_last(r->position, -1, r->failed_part);
  }
  wall0_ = now_seconds();
  collisions0_ = 0;
  for (auto& r : local_) {
    const RunProgress p = r->run->progress();
    r->collisions = p.collisions, r->time = p.time;
    collisions0_ += p.collisions;
  }
  for (bool first = true;; first = false) {
    long round = LONG_MAX, last = 0;
    for (const auto& r : local_)
      if (r->live())
        round = std::min(round, r->run->intervals()), last = std::max(last, r->run->intervals());
    round = rk.min(round), last = rk.max(last);
    if (round == LONG_MAX) break;  // every replica has ended
    // A run resumed with every replica at a check round that was not checked yet (stopped or killed
    // there) checks it now, as the uninterrupted run did.
    if (first && target && round > 0 && round == last && next_target_check(round - 1) == round &&
        pooled_target_reached()) {
      stop_ = StopReason::TargetReached;
      for (auto& r : local_)
        if (r->failed_part.empty()) r->run->end_with(stop_);
      break;
    }
    long leg_end = LONG_MAX;
    if (target) leg_end = next_target_check(round);
    if (checkpoints)
      leg_end = std::min(leg_end, (round / sim.checkpoint_every + 1) * sim.checkpoint_every);
    // A signal only this rank received reaches the others here, before any of them runs on.
    const long before = rk.max(stop ? stop->load() : 0);
    if (before == 0) run_leg(stop, progress_fn, leg_end);
    const long signal = before != 0 ? before : rk.max(stop ? stop->load() : 0);
    if (signal != 0) {
      stop_ = stop_reason_of(static_cast<int>(signal));
      for (auto& r : local_)
        if (r->failed_part.empty()) r->run->end_with(stop_);
      break;
    }
    if (target && leg_end == next_target_check(leg_end - 1) && pooled_target_reached()) {
      stop_ = StopReason::TargetReached;
      for (auto& r : local_)
        if (r->failed_part.empty()) r->run->end_with(stop_);
      break;
    }
    if (checkpoints && leg_end % sim.checkpoint_every == 0) write_checkpoint();
  }
  rk.agree([&] {
    if (checkpoints_) checkpoints_->finish();
  });
  wall_seconds_ += now_seconds() - wall0_;
}

bool ReplicaSet::pooled_target_reached() {
  const Ranks& rk = ranks();
  long blocks = 0;
  auto measured = [](const Replica& r) -> const Measurement* {  // failed replicas are not pooled
    return r.failed_part.empty() && !r.run->failed() ? r.run->measurement() : nullptr;
  };
  for (const auto& r : local_)
    if (const Measurement* m = measured(*r)) blocks += static_cast<long>(m->blocks().blocks());
  if (rk.sum(blocks) < 32) return false;
  auto reached_by = [this](const Measurement& pooled) {
    const BlockEstimate e = target_estimate(pooled, to_string(scene_.measure.target));
    const double rel = e.error / std::max(std::abs(e.value), 1e-300);
    return e.converged && rel < scene_.measure.target_rel_error;
  };
  if (!rk.active()) {  // in place: the blocks are copied once, into the pooled series
    std::vector<const Measurement*> parts;
    for (const auto& r : local_) {
      const Measurement* m = measured(*r);
      if (m && m->blocks().blocks() > 0) parts.push_back(m);
    }
    return reached_by(pooled_measurement(parts));
  }
  std::vector<ReplicaPart> mine;
  for (const auto& r : local_) {
    const Measurement* m = measured(*r);
    if (m && m->blocks().blocks() > 0) mine.push_back({r->index, doubles_as_bytes(m->state())});
  }
  const std::vector<ReplicaPart> all = unpack_parts(rk.gather(pack_parts(mine)));
  long reached = 0;  // decided on the root, known to all by the maximum over ranks
  rk.agree([&] {
    if (!rk.is_root()) return;
    std::vector<std::vector<double>> states;
    for (const auto& p : all) states.push_back(bytes_as_doubles(p.image));
    reached = reached_by(pooled_measurement(scene_, states)) ? 1 : 0;
  });
  return rk.max(reached) > 0;
}

std::vector<unsigned char> ReplicaSet::checkpoint_image(Replica& r) {
  if (!r.failed_part.empty()) return r.failed_part;
  H5File part(fmt::format("replica-{}", r.index), H5File::Mode::Memory);
  if (r.run->mid_interval()) {  // failed: its summary, no checkpoint
    const SimulationResult res = r.run->result();
    r.run->write_part(part, res);
  } else {
    r.run->write_checkpoint_group(part);
  }
  return part.image();
}

std::vector<ReplicaPart> ReplicaSet::checkpoint_parts() {
  std::vector<ReplicaPart> mine;
  for (auto& r : local_) mine.push_back({r->index, checkpoint_image(*r)});
  return mine;
}

void ReplicaSet::write_checkpoint() {
  std::vector<ReplicaPart> all = unpack_parts(ranks().gather(pack_parts(checkpoint_parts())));
  if (ranks().is_root()) checkpoints_->write(std::move(all));
}

SimulationResult ReplicaSet::write(const std::string& path) {
  const Ranks& rk = ranks();
  // Each replica's analysis on the threads; the in-memory files take the HDF5 lock in turn.
  std::vector<ReplicaPart> mine(local_.size());
  std::atomic<size_t> next{0};
  std::exception_ptr failure;
  std::mutex mu;
  auto work = [&] {
    for (size_t i; (i = next++) < local_.size();) {
      Replica& r = *local_[i];
      try {
        if (!r.failed_part.empty()) {
          mine[i] = {r.index, r.failed_part};
          continue;
        }
        const SimulationResult res = r.run->result();
        std::string warnings;
        for (const auto& w : res.warnings) warnings += (warnings.empty() ? "" : "\n") + w;
        H5File part(fmt::format("replica-{}", r.index), H5File::Mode::Memory);
        r.run->write_part(part, res);
        part.attr(run_paths::kSimulation, "warnings", warnings);
        mine[i] = {r.index, part.image()};
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mu);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  rk.agree([&] {
    std::vector<std::thread> pool;
    for (size_t t = 1; t < std::min(local_.size(), thread_count()); ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
  });
  const std::vector<ReplicaPart> all = unpack_parts(rk.gather(pack_parts(mine)));
  SimulationResult pooled;
  rk.agree([&] {
    if (!rk.is_root()) return;
    pooled = write_replicated_run(path, {scene_, stop_, wall_seconds_}, all);
    std::error_code ec;  // the file holds every replica's final checkpoint
    if (pooled.resumable && !options_.checkpoint_path.empty())
      std::filesystem::remove(options_.checkpoint_path, ec);
  });
  // Every rank ends as the root does (its exit code).
  std::string failure_text = pooled.failure;
  rk.broadcast(failure_text);
  if (!rk.is_root())
    pooled.stop = failure_text.empty() ? stop_ : StopReason::Failed,
    pooled.stopped = to_string(pooled.stop), pooled.failure = failure_text;
  return pooled;
}

}  // namespace granflux
