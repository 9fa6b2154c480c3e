// MPI side of `granflux sweep`: when the program was started by mpirun (and built with
// GRANFLUX_MPI), every rank takes the next unfinished point from a shared counter on rank 0 (MPI
// one-sided fetch-and-add, so points are handed out dynamically and rank 0 computes too); rank 0
// gathers.
#pragma once
#include "coupling/ranks.hpp"
#include "coupling/sweeps/sweep.hpp"

namespace granflux {

class SweepRanks {
 public:
  SweepRanks() : ranks_(Ranks::world()), rank_(ranks_.rank()), size_(ranks_.size()) {}
  bool active() const { return ranks_.active(); }
  bool is_root() const { return ranks_.is_root(); }
  // Runs the unfinished points over all ranks; returns how many were run (on rank 0: by all ranks).
  int run(const SweepSpec& spec, const PointRunner& run);

 private:
  const Ranks& ranks_;
  int rank_ = 0, size_ = 1;
};

}  // namespace granflux
