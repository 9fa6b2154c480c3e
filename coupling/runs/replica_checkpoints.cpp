// ReplicaCheckpoints (see replica_checkpoints.hpp).
#include "coupling/runs/replica_checkpoints.hpp"

#include "core/error.hpp"

namespace granflux {

ReplicaCheckpoints::ReplicaCheckpoints(std::string path, const Scene& scene,
                                       std::vector<long> indices, std::vector<long> starts)
    : path_(std::move(path)),
      scene_(scene),
      indices_(std::move(indices)),
      starts_(std::move(starts)),
      last_(indices_.size()) {}

ReplicaCheckpoints::~ReplicaCheckpoints() {
  if (writer_.joinable()) writer_.join();
}

void ReplicaCheckpoints::hand_in(size_t position, long round, std::vector<unsigned char> image) {
  const std::lock_guard<std::mutex> lock(mu_);
  auto& slot = rounds_[round];
  slot.resize(indices_.size());
  slot[position] = std::move(image);
  write_complete_rounds();
}

void ReplicaCheckpoints::hand_in_last(size_t position, long intervals,
                                      std::vector<unsigned char> image) {
  const std::lock_guard<std::mutex> lock(mu_);
  last_[position] = std::make_pair(intervals, std::move(image));
  write_complete_rounds();
}

void ReplicaCheckpoints::write_complete_rounds() {
  while (!rounds_.empty()) {
    auto& [round, slot] = *rounds_.begin();
    std::vector<ReplicaPart> parts;
    bool never = false;
    for (size_t p = 0; p < indices_.size(); ++p) {
      if (slot[p])
        parts.push_back({indices_[p], *slot[p]});
      else if (last_[p] && last_[p]->first <= round)
        parts.push_back({indices_[p], last_[p]->second});
      else if (starts_[p] >= round)
        never = true;  // replica p began past this round
      else
        return;  // replica p has yet to reach this round
    }
    rounds_.erase(rounds_.begin());
    if (!never) write(std::move(parts));
  }
}

void ReplicaCheckpoints::write(std::vector<ReplicaPart> parts) {
  if (writer_.joinable()) writer_.join();
  // The replicas write no HDF5 file while they run, so the writer mostly holds the library's
  // lock alone; a replica handing in meanwhile waits for it.
  writer_ = std::thread([this, parts = std::move(parts)] {
    try {
      write_replica_checkpoints(path_, scene_, parts);
    } catch (const std::exception& e) {
      failure_ = e.what();
    }
  });
}

void ReplicaCheckpoints::finish() {
  if (writer_.joinable()) writer_.join();
  if (!failure_.empty()) throw ComputeError(failure_);
}

}  // namespace granflux
