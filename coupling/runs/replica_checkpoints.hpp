// The periodic checkpoint file of replicas, written behind the run: on threads each replica hands
// in its checkpoint when it reaches a checkpoint round (simulation.checkpoint_every), and the file
// for a round is written, by a thread of its own, once every replica has handed that round in or
// has ended before it; over MPI ranks the root hands in all replicas at once. A file so holds every
// replica at one round, which a resumed run needs for its pooled target checks.
#pragma once
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/scene.hpp"
#include "coupling/runs/replica_file.hpp"

namespace granflux {

class ReplicaCheckpoints {
 public:
  // indices: the replicas' indices, in the order the positions below refer to; starts: the sample
  // intervals each has run already (a resumed run's replicas may stand at different rounds).
  ReplicaCheckpoints(std::string path, const Scene& scene, std::vector<long> indices,
                     std::vector<long> starts);
  ~ReplicaCheckpoints();
  ReplicaCheckpoints(const ReplicaCheckpoints&) = delete;
  ReplicaCheckpoints& operator=(const ReplicaCheckpoints&) = delete;

  // Replica at `position` reached checkpoint round `round` in this state (an in-memory file).
  void hand_in(size_t position, long round, std::vector<unsigned char> image);
  // It ended (or failed) after `intervals` sample intervals: this part stands for it in every
  // later round.
  void hand_in_last(size_t position, long intervals, std::vector<unsigned char> image);
  // Writes a whole set of parts now (behind the run).
  void write(std::vector<ReplicaPart> parts);
  // Waits for the file being written; rethrows its failure.
  void finish();

 private:
  void write_complete_rounds();  // under mu_
  std::string path_;
  Scene scene_;
  std::vector<long> indices_, starts_;
  std::mutex mu_;
  std::map<long, std::vector<std::optional<std::vector<unsigned char>>>> rounds_;
  std::vector<std::optional<std::pair<long, std::vector<unsigned char>>>> last_;
  std::thread writer_;
  std::string failure_;
};

}  // namespace granflux
