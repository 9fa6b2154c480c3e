// Time-weighted distributions of v_x and v_y in chosen stripes: each flight adds the time it spends
// in such a stripe to the bins of its v_x and v_y on [-v_max, v_max]; speeds beyond go to an
// overflow count.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "particles/stripe_grid.hpp"

namespace granflux {

class VelocityHistogram {
 public:
  VelocityHistogram(const StripeGrid& g, const std::vector<int>& stripes, int bins, double v_max)
      : grid_(g), slot_(g.size(), -1), bins_(bins), v_max_(v_max), scale_(bins / (2.0 * v_max)) {
    for (size_t s = 0; s < stripes.size(); ++s) slot_[stripes[s]] = static_cast<int>(s);
    acc_.assign(stripes.size() * per_stripe(), 0.0);
  }
  // Per stripe: bins of v_x, bins of v_y, then the overflow time of v_x and of v_y.
  size_t per_stripe() const { return 2 * static_cast<size_t>(bins_) + 2; }
  int bins() const { return bins_; }
  double v_max() const { return v_max_; }

  void flight(double x0, double vx, double vy, double dt) {
    grid_.split(x0, x0 + vx * dt, [&](int k, double fraction) {
      if (slot_[k] < 0) return;
      double* a = &acc_[static_cast<size_t>(slot_[k]) * per_stripe()];
      const double t = fraction * dt;
      add(a, 0, vx, t);
      add(a, 1, vy, t);
    });
  }
  size_t width() const { return acc_.size(); }
  void flush(double* out) {
    std::copy(acc_.begin(), acc_.end(), out);
    std::fill(acc_.begin(), acc_.end(), 0.0);
  }

 private:
  void add(double* a, int component, double v, double t) const {
    const double b = std::floor((v + v_max_) * scale_);
    if (b >= 0 && b < bins_)
      a[component * bins_ + static_cast<int>(b)] += t;
    else
      a[2 * bins_ + component] += t;
  }
  StripeGrid grid_;
  std::vector<int> slot_;
  int bins_;
  double v_max_, scale_;
  std::vector<double> acc_;
};

}  // namespace granflux
