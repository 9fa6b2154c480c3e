// SweepRanks (see sweep_ranks.hpp); without GRANFLUX_MPI it is a single rank.
#include "coupling/sweeps/sweep_ranks.hpp"

#include <stdexcept>

#include "core/error.hpp"

#ifdef GRANFLUX_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace granflux {

int SweepRanks::run(const SweepSpec& spec, const PointRunner& runner) {
#ifdef GRANFLUX_MPI
  // Rank 0 decides what is left to do, so that all ranks share one list.
  std::vector<int> todo;
  int n = 0;
  if (rank_ == 0) {
    for (const auto& p : spec.points)
      if (!point_done(spec, p.index)) todo.push_back(p.index);
    n = static_cast<int>(todo.size());
  }
  MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
  todo.resize(n);
  MPI_Bcast(todo.data(), n, MPI_INT, 0, MPI_COMM_WORLD);
  int* counter = nullptr;
  MPI_Win win;
  MPI_Win_allocate(rank_ == 0 ? sizeof(int) : 0, sizeof(int), MPI_INFO_NULL, MPI_COMM_WORLD,
                   &counter, &win);
  if (rank_ == 0) *counter = 0;
  MPI_Barrier(MPI_COMM_WORLD);
  int mine = 0, failed = 0;
  const int one = 1;
  for (;;) {
    int k = 0;
    MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, win);
    MPI_Fetch_and_op(&one, &k, MPI_INT, 0, 0, MPI_SUM, win);
    MPI_Win_unlock(0, win);
    if (k >= n) break;
    try {
      run_point(spec, spec.points[todo[k]], runner);
      ++mine;
    } catch (const std::exception&) {
      failed = 1;
      break;
    }
  }
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Win_free(&win);
  int total = 0, any_failed = 0;
  MPI_Reduce(&mine, &total, 1, MPI_INT, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Allreduce(&failed, &any_failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (any_failed) throw ComputeError("sweep: a point failed on some rank (run again to continue)");
  return total;
#else
  (void)spec, (void)runner;
  throw std::logic_error("SweepRanks::run without MPI");
#endif
}

}  // namespace granflux
