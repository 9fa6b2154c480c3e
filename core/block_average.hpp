// Error bars by block averaging (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461 (1989)): extensive
// sums are kept per time block; blocks are merged pairwise level by level, and the error of a
// derived quantity is the pooled sigma of the plateau of its blocking curve sigma(level), found
// from the coarsest level down.
#pragma once
#include <cstddef>
#include <functional>
#include <vector>

namespace granflux {

struct BlockEstimate {
  double value = 0, error = 0;
  int blocks = 0;          // blocks at the finest level of the plateau
  bool converged = false;  // the plateau spans at least three levels (a factor 4 in block length)
};

class BlockSeries {
 public:
  // width: number of extensive sums per block; capacity: stored blocks before pairs are merged.
  explicit BlockSeries(size_t width = 0, size_t capacity = 1024);

  // One fine block: its sums and duration. Fine blocks are combined as the store fills, so that all
  // stored blocks hold the same number of fine blocks; the partial one counts in the totals only.
  void push(const double* raw, double duration);
  size_t width() const { return width_; }
  size_t blocks() const { return count_; }
  size_t fine_blocks_per_block() const { return factor_; }
  double duration() const { return total_duration_; }
  const std::vector<double>& totals() const { return totals_; }

  // f(raw sums, duration, out[dim]) turns sums into the derived quantities; value = f(totals).
  using Estimator = std::function<void(const double* raw, double duration, double* out)>;
  enum Mode { kAnalyse, kValuesOnly };
  std::vector<BlockEstimate> analyse(const Estimator& f, size_t dim) const {
    return analyse(kAnalyse, f, dim);
  }
  std::vector<BlockEstimate> analyse(Mode mode, const Estimator& f, size_t dim) const;
  // Independent series of the same sums one after another (replicas of a run): each part's blocks
  // are merged in consecutive groups up to the longest part's fine blocks per block, so that all
  // blocks are alike; a part's last incomplete group, like a partial block, counts in the totals
  // only. The result is for analysis and is not pushed to.
  static BlockSeries pooled(const std::vector<const BlockSeries*>& parts);
  // The stored blocks except [b0, b1), with totals from the blocks kept (for jackknife resampling).
  BlockSeries without(size_t b0, size_t b1) const;

  std::vector<double> state() const;
  void restore(const std::vector<double>& s);

 private:
  size_t width_, capacity_, factor_ = 1, count_ = 0, pending_count_ = 0;
  std::vector<double> data_, durations_, pending_, totals_;
  double pending_duration_ = 0, total_duration_ = 0;
};

}  // namespace granflux
