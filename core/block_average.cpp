// Block storage with on-the-fly pairwise merging, and the blocking analysis (see
// block_average.hpp).
#include "core/block_average.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace granflux {

BlockSeries::BlockSeries(size_t width, size_t capacity)
    : width_(width),
      capacity_(std::max<size_t>(capacity & ~size_t{1}, 2)),
      pending_(width, 0.0),
      totals_(width, 0.0) {
  data_.reserve(capacity_ * width_);
}

void BlockSeries::push(const double* raw, double duration) {
  for (size_t c = 0; c < width_; ++c) pending_[c] += raw[c], totals_[c] += raw[c];
  pending_duration_ += duration;
  total_duration_ += duration;
  if (++pending_count_ < factor_) return;
  if (count_ == capacity_) {  // merge neighbours: half as many blocks, each twice as long
    for (size_t b = 0; b < count_ / 2; ++b) {
      for (size_t c = 0; c < width_; ++c)
        data_[b * width_ + c] = data_[2 * b * width_ + c] + data_[(2 * b + 1) * width_ + c];
      durations_[b] = durations_[2 * b] + durations_[2 * b + 1];
    }
    count_ /= 2;
    data_.resize(count_ * width_);
    durations_.resize(count_);
    factor_ *= 2;
    if (pending_count_ < factor_) return;
  }
  data_.insert(data_.end(), pending_.begin(), pending_.end());
  durations_.push_back(pending_duration_);
  ++count_;
  std::fill(pending_.begin(), pending_.end(), 0.0);
  pending_duration_ = 0;
  pending_count_ = 0;
}

BlockSeries BlockSeries::pooled(const std::vector<const BlockSeries*>& parts) {
  if (parts.empty()) return BlockSeries();
  size_t factor = 1, capacity = 2;
  for (const BlockSeries* p : parts) {
    if (p->width_ != parts[0]->width_)
      throw ComputeError(
          fmt::format("pooling block series of {} and {} sums", parts[0]->width_, p->width_));
    factor = std::max(factor, p->factor_), capacity = std::max(capacity, p->capacity_);
  }
  BlockSeries r(parts[0]->width_, capacity);
  r.factor_ = factor;
  const size_t w = r.width_;
  for (const BlockSeries* p : parts) {
    const size_t m = factor / p->factor_;  // both are powers of two
    for (size_t b = 0; b + m <= p->count_; b += m) {
      r.data_.insert(r.data_.end(), p->data_.begin() + b * w, p->data_.begin() + (b + 1) * w);
      double d = p->durations_[b];
      for (size_t k = b + 1; k < b + m; ++k) {
        for (size_t c = 0; c < w; ++c) r.data_[r.count_ * w + c] += p->data_[k * w + c];
        d += p->durations_[k];
      }
      r.durations_.push_back(d);
      ++r.count_;
    }
    for (size_t c = 0; c < w; ++c) r.totals_[c] += p->totals_[c];
    r.total_duration_ += p->total_duration_;
  }
  return r;
}

BlockSeries BlockSeries::without(size_t b0, size_t b1) const {
  BlockSeries r(width_, capacity_);
  r.factor_ = factor_;
  std::fill(r.totals_.begin(), r.totals_.end(), 0.0);
  for (size_t b = 0; b < count_; ++b) {
    if (b >= b0 && b < b1) continue;
    r.data_.insert(r.data_.end(), data_.begin() + b * width_, data_.begin() + (b + 1) * width_);
    r.durations_.push_back(durations_[b]);
    for (size_t c = 0; c < width_; ++c) r.totals_[c] += data_[b * width_ + c];
    r.total_duration_ += durations_[b];
    ++r.count_;
  }
  return r;
}

std::vector<BlockEstimate> BlockSeries::analyse(Mode mode, const Estimator& f, size_t dim) const {
  std::vector<BlockEstimate> est(dim);
  std::vector<double> out(dim);
  f(totals_.data(), total_duration_, out.data());
  for (size_t c = 0; c < dim; ++c) est[c].value = out[c];
  if (count_ < 2 || mode == kValuesOnly) {
    for (auto& e : est) e.blocks = static_cast<int>(count_);
    return est;
  }
  // sigma[level][c] and its own error, for levels with at least 8 blocks (level 0 always).
  std::vector<std::vector<double>> sigma, delta;
  std::vector<int> nblocks;
  std::vector<double> raw(width_), sum(dim), sum2(dim);
  for (size_t level = 0;; ++level) {
    const size_t m = size_t{1} << level, nb = count_ / m;
    if (nb < 8 && level > 0) break;
    std::fill(sum.begin(), sum.end(), 0.0), std::fill(sum2.begin(), sum2.end(), 0.0);
    for (size_t b = 0; b < nb; ++b) {
      std::fill(raw.begin(), raw.end(), 0.0);
      double d = 0;
      for (size_t k = b * m; k < (b + 1) * m; ++k) {
        for (size_t c = 0; c < width_; ++c) raw[c] += data_[k * width_ + c];
        d += durations_[k];
      }
      f(raw.data(), d, out.data());
      for (size_t c = 0; c < dim; ++c) sum[c] += out[c], sum2[c] += out[c] * out[c];
    }
    std::vector<double> s(dim), ds(dim);
    for (size_t c = 0; c < dim; ++c) {
      const double mean = sum[c] / nb,
                   var = std::max(0.0, sum2[c] / nb - mean * mean) * nb / (nb - 1.0);
      s[c] = std::sqrt(var / nb);
      ds[c] = s[c] / std::sqrt(2.0 * (nb - 1.0));
    }
    sigma.push_back(s), delta.push_back(ds), nblocks.push_back(static_cast<int>(nb));
    if (nb < 16) break;
  }
  // The plateau is found from the coarse end: levels are pooled (weights nb - 1, as for variances)
  // while the next finer one agrees with the pool within 2 of their combined errors. A curve that
  // still rises at the fine levels (correlations) or falls there (a bounded time integral, as a
  // flux in a closed box) leaves those levels out; pooling, not the largest sigma, keeps the
  // estimate unbiased on the plateau.
  const size_t L = sigma.size();
  for (size_t c = 0; c < dim; ++c) {
    double weight = nblocks[L - 1] - 1.0, pooled = weight * sigma[L - 1][c] * sigma[L - 1][c];
    size_t finest = L - 1;
    while (finest > 0) {
      const size_t l = finest - 1;
      const double s = std::sqrt(pooled / weight), ds = s / std::sqrt(2.0 * weight);
      if (std::abs(sigma[l][c] - s) > 2.0 * std::hypot(delta[l][c], ds)) break;
      weight += nblocks[l] - 1.0, pooled += (nblocks[l] - 1.0) * sigma[l][c] * sigma[l][c];
      finest = l;
    }
    est[c].error = std::sqrt(pooled / weight);
    est[c].blocks = nblocks[finest];
    est[c].converged = L - finest >= 3;
  }
  return est;
}

std::vector<double> BlockSeries::state() const {
  std::vector<double> s = {static_cast<double>(width_),
                           static_cast<double>(capacity_),
                           static_cast<double>(factor_),
                           static_cast<double>(count_),
                           static_cast<double>(pending_count_),
                           pending_duration_,
                           total_duration_};
  s.insert(s.end(), pending_.begin(), pending_.end());
  s.insert(s.end(), totals_.begin(), totals_.end());
  s.insert(s.end(), durations_.begin(), durations_.end());
  s.insert(s.end(), data_.begin(), data_.end());
  return s;
}

void BlockSeries::restore(const std::vector<double>& s) {
  for (size_t k = 0; k < std::min<size_t>(s.size(), 5);
       ++k)  // counts: whole numbers a size_t holds
    if (!(s[k] >= 0 && s[k] <= 1e15 && s[k] == std::floor(s[k])))
      throw InputError(
          "checkpoint: the measurement block store holds a count that is not a whole number");
  if (s.size() < 7 || static_cast<size_t>(s[0]) != width_ || static_cast<size_t>(s[1]) != capacity_)
    throw InputError(
        "checkpoint: the measurement block store does not match this scene's observers");
  factor_ = static_cast<size_t>(s[2]), count_ = static_cast<size_t>(s[3]),
  pending_count_ = static_cast<size_t>(s[4]);
  pending_duration_ = s[5], total_duration_ = s[6];
  if (s.size() != 7 + 2 * width_ + count_ * (1 + width_))
    throw InputError("checkpoint: the measurement block store has the wrong length");
  auto it = s.begin() + 7;
  pending_.assign(it, it + width_), it += width_;
  totals_.assign(it, it + width_), it += width_;
  durations_.assign(it, it + count_), it += count_;
  data_.assign(it, s.end());
}

}  // namespace granflux
