// Warm-up detection by a drift test on the global time series: the run is taken as stationary when
// the mean kinetic energy of the last m sample intervals agrees with that of the m before them
// within 2 combined standard errors (each from its own scatter), in two successive windows.
#pragma once
#include <cmath>
#include <vector>

namespace granflux {

class DriftTest {
 public:
  explicit DriftTest(int window = 10) : m_(window) {}
  // Feeds the time-averaged value over one sample interval; true once stationary.
  bool add(double mean) {
    history_.push_back(mean);
    if (static_cast<int>(history_.size()) < 2 * m_) return false;
    passes_ = agree() ? passes_ + 1 : 0;
    return passes_ >= 2;
  }
  int samples() const { return static_cast<int>(history_.size()); }
  const std::vector<double>& history() const { return history_; }
  void restore(const std::vector<double>& h) {
    history_.clear();
    passes_ = 0;
    for (double v : h) add(v);
  }

 private:
  bool agree() const {
    const size_t n = history_.size();
    double ma = 0, mb = 0, va = 0, vb = 0;
    for (int i = 0; i < m_; ++i) ma += history_[n - 2 * m_ + i], mb += history_[n - m_ + i];
    ma /= m_, mb /= m_;
    for (int i = 0; i < m_; ++i) {
      va += std::pow(history_[n - 2 * m_ + i] - ma, 2);
      vb += std::pow(history_[n - m_ + i] - mb, 2);
    }
    const double se = std::sqrt((va + vb) / (m_ * (m_ - 1.0)));
    return std::abs(mb - ma) <= 2.0 * se;
  }
  int m_;
  int passes_ = 0;
  std::vector<double> history_;
};

}  // namespace granflux
