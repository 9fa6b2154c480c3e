// The run file of replicated runs: /simulation holds the pooled summary, /observables the profiles
// from the pooled blocks of all replicas (core/block_average.hpp, BlockSeries::pooled) with the
// replica-to-replica scatter as a check, and /replicas/<k> each replica's summary, time series, own
// profiles and checkpoint. A replica's part reaches the root rank as the bytes of an in-memory HDF5
// file.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/h5file.hpp"
#include "coupling/runs/simulation_run.hpp"

namespace granflux {

namespace replica_paths {
inline constexpr const char* kReplicas = "/replicas";
inline constexpr const char* kPooled = "/replicas/pooled";  // indices of the pooled replicas
std::string group(long k);                                  // "/replicas/<k>"
}  // namespace replica_paths

// One replica's part of the file: the bytes of an in-memory file laid out like a run file.
struct ReplicaPart {
  long index = 0;
  std::vector<unsigned char> image;
};
std::vector<unsigned char> pack_parts(const std::vector<ReplicaPart>& parts);
// Every rank's packed parts, in replica order.
std::vector<ReplicaPart> unpack_parts(const std::vector<std::vector<unsigned char>>& packed);

// The measurement of replicas pooled (in replica order; all measured, on the same histogram bins).
Measurement pooled_measurement(const std::vector<const Measurement*>& parts);
// The same from their states (checkpoint layout).
Measurement pooled_measurement(const Scene& scene, const std::vector<std::vector<double>>& states);
// The pooled measurement of a replicated run file (what load_run analyses).
std::shared_ptr<Measurement> read_pooled_measurement(const H5File& f, const Scene& scene);

struct ReplicatedRun {
  Scene scene;
  StopReason stop = StopReason::Finished;  // Finished, TargetReached or the signal's
  double wall_seconds = 0;
};
// Writes the run file from every replica's part; returns the pooled result.
SimulationResult write_replicated_run(const std::string& path, const ReplicatedRun& run,
                                      const std::vector<ReplicaPart>& parts);
// The periodic checkpoint file: the header and /replicas/<k>/checkpoint of every replica.
void write_replica_checkpoints(const std::string& path, const Scene& scene,
                               const std::vector<ReplicaPart>& parts);

}  // namespace granflux
