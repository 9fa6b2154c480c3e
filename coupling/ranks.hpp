// The MPI layer of granflux: the ranks of a program started by mpirun (built with GRANFLUX_MPI),
// else one rank. Sweeps hand points out over them (sweeps/sweep_ranks.hpp); replicas of a run are
// spread over them (runs/replica_set.hpp). A plain run never initialises MPI.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace granflux {

class Ranks {
 public:
  // The process's ranks; MPI is initialised on first use, only under a launcher, and finalised at
  // exit.
  static Ranks& world();
  // One rank, this process alone, whatever launched it (a sweep point's replicas).
  static const Ranks& alone();
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;
  ~Ranks();

  bool active() const { return size_ > 1; }
  bool is_root() const { return rank_ == 0; }
  int rank() const { return rank_; }
  int size() const { return size_; }

  long max(long v) const;  // over all ranks
  long min(long v) const;
  long sum(long v) const;
  void broadcast(std::string& s, int from = 0) const;  // rank `from`'s value on every rank
  // Runs f on every rank; when it threw on any rank, every rank throws: the rank's own exception
  // where it threw, elsewhere a ComputeError with the first failing rank's message. So no rank is
  // left waiting in a collective that the others have left.
  void agree(const std::function<void()>& f) const;
  // Every rank's bytes, in rank order, on the root (elsewhere: empty).
  std::vector<std::vector<unsigned char>> gather(const std::vector<unsigned char>& mine) const;

 private:
  explicit Ranks(bool use_mpi);
  int rank_ = 0, size_ = 1;
  [[maybe_unused]] bool initialised_ = false;  // used only when built with MPI
};

}  // namespace granflux
