// MPI side of `granflux sweep`: when the program was started by mpirun (and built with
// GRANFLUX_MPI), every rank takes the next unfinished point from a shared counter on rank 0 (MPI
// one-sided fetch-and-add, so points are handed out dynamically and rank 0 computes too); rank 0
// gathers.
#pragma once
#include "coupling/sweeps/sweep.hpp"

namespace granflux {

class SweepRanks {
 public:
  SweepRanks();
  ~SweepRanks();
  SweepRanks(const SweepRanks&) = delete;
  SweepRanks& operator=(const SweepRanks&) = delete;
  bool active() const { return size_ > 1; }
  bool is_root() const { return rank_ == 0; }
  // Runs the unfinished points over all ranks; returns how many were run (on rank 0: by all ranks).
  int run(const SweepSpec& spec, const PointRunner& run);

 private:
  int rank_ = 0, size_ = 1;
  [[maybe_unused]] bool initialised_ = false;  // used only when built with MPI
};

}  // namespace granflux
