// Ranks (see ranks.hpp); without GRANFLUX_MPI, or outside a launcher, it is a single rank.
#include "coupling/ranks.hpp"

#include <fmt/format.h>

#include <climits>
#include <cstdlib>
#include <exception>

#include "core/error.hpp"

#ifdef GRANFLUX_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace granflux {

Ranks& Ranks::world() {
  static Ranks ranks(true);
  return ranks;
}

const Ranks& Ranks::alone() {
  static const Ranks ranks(false);
  return ranks;
}

Ranks::Ranks([[maybe_unused]] bool use_mpi) {
#ifdef GRANFLUX_MPI
  if (!use_mpi) return;
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE")) return;
  int flag = 0;
  MPI_Initialized(&flag);
  if (!flag) MPI_Init(nullptr, nullptr), initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#endif
}

Ranks::~Ranks() {
#ifdef GRANFLUX_MPI
  if (initialised_) MPI_Finalize();
#endif
}

long Ranks::max(long v) const {
#ifdef GRANFLUX_MPI
  if (active()) MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_LONG, MPI_MAX, MPI_COMM_WORLD);
#endif
  return v;
}

long Ranks::min(long v) const {
#ifdef GRANFLUX_MPI
  if (active()) MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_LONG, MPI_MIN, MPI_COMM_WORLD);
#endif
  return v;
}

long Ranks::sum(long v) const {
#ifdef GRANFLUX_MPI
  if (active()) MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
#endif
  return v;
}

void Ranks::broadcast([[maybe_unused]] std::string& s, [[maybe_unused]] int from) const {
#ifdef GRANFLUX_MPI
  if (!active()) return;
  long n = static_cast<long>(s.size());
  MPI_Bcast(&n, 1, MPI_LONG, from, MPI_COMM_WORLD);
  s.resize(static_cast<size_t>(n));
  if (n > 0) MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, from, MPI_COMM_WORLD);
#endif
}

void Ranks::agree(const std::function<void()>& f) const {
  std::exception_ptr failure;
  std::string message;
  try {
    f();
  } catch (const std::exception& e) {
    failure = std::current_exception(), message = e.what();
  }
  if (!active()) {
    if (failure) std::rethrow_exception(failure);
    return;
  }
  const long first = -max(failure ? -static_cast<long>(rank_) : -static_cast<long>(size_));
  if (first >= size_) return;
  broadcast(message, static_cast<int>(first));
  if (failure) std::rethrow_exception(failure);
  throw ComputeError(fmt::format("rank {}: {}", first, message));
}

std::vector<std::vector<unsigned char>> Ranks::gather(
    const std::vector<unsigned char>& mine) const {
  if (!active()) return {mine};
#ifdef GRANFLUX_MPI
  // The sizes first, checked by every rank before any data moves.
  const long n = static_cast<long>(mine.size());
  std::vector<long> sizes(is_root() ? size_ : 0);
  MPI_Gather(&n, 1, MPI_LONG, sizes.data(), 1, MPI_LONG, 0, MPI_COMM_WORLD);
  long total = 0;
  for (long v : sizes) total += v;
  total = max(total);
  if (total > INT_MAX)
    throw ComputeError(fmt::format("{} bytes gathered at once (MPI allows {})", total, INT_MAX));
  std::vector<int> counts(sizes.size()), offsets(sizes.size());
  std::vector<unsigned char> all(is_root() ? static_cast<size_t>(total) : 0);
  for (size_t r = 0, at = 0; r < sizes.size(); at += static_cast<size_t>(sizes[r]), ++r)
    counts[r] = static_cast<int>(sizes[r]), offsets[r] = static_cast<int>(at);
  MPI_Gatherv(mine.data(), static_cast<int>(n), MPI_UNSIGNED_CHAR, all.data(), counts.data(),
              offsets.data(), MPI_UNSIGNED_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::vector<unsigned char>> out;
  for (size_t r = 0; r < sizes.size(); ++r)
    out.emplace_back(all.begin() + offsets[r], all.begin() + offsets[r] + sizes[r]);
  return out;
#else
  return {mine};
#endif
}

}  // namespace granflux
