// Stripes of width w covering x in [-Lx/2, Lx/2] (docs/design.md §3). An x-interval [xa, xb] is
// split exactly: stripe k receives the fraction |[xa, xb] ∩ stripe k| / |xb - xa| (all of it if xa
// == xb). Flights use it for the time spent per stripe, collisions for the segment distribution of
// Eq. (5).
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

namespace granflux {

class StripeGrid {
 public:
  StripeGrid() = default;
  // Periodic grids wrap intervals that leave the box; otherwise indices are clamped (round-off
  // only).
  StripeGrid(double Lx, int n, bool periodic)
      : x0_(-Lx / 2), w_(Lx / n), n_(n), periodic_(periodic) {}

  int size() const { return n_; }
  double width() const { return w_; }
  double edge(int k) const { return x0_ + k * w_; }
  double centre(int k) const { return x0_ + (k + 0.5) * w_; }
  int index(double x) const { return wrap(static_cast<long>(std::floor((x - x0_) / w_))); }
  // Position of x within its stripe, in [0, 1].
  double offset_in_stripe(double x) const {
    const double u = (x - x0_) / w_;
    return std::clamp(u - std::floor(u), 0.0, 1.0);
  }
  // Fraction of stripe k that disk centres can reach, [x_lo, x_hi].
  double accessible_fraction(int k, double x_lo, double x_hi) const {
    const double a = std::max(edge(k), x_lo), b = std::min(edge(k + 1), x_hi);
    // Edges differ from k w by round-off: 1 + 2e-16 is 1.
    return std::clamp((b - a) / w_, 0.0, 1.0);
  }

  // Calls f(k, fraction) for each stripe the interval from xa to xb touches.
  template <class F>
  void split(double xa, double xb, F&& f) const {
    if (xb < xa) std::swap(xa, xb);
    const long ka = static_cast<long>(std::floor((xa - x0_) / w_));
    const long kb = static_cast<long>(std::floor((xb - x0_) / w_));
    if (ka == kb || xb == xa) return f(wrap(ka), 1.0);
    const double inv = 1.0 / (xb - xa);
    f(wrap(ka), (x0_ + (ka + 1) * w_ - xa) * inv);
    for (long k = ka + 1; k < kb; ++k) f(wrap(k), w_ * inv);
    f(wrap(kb), (xb - (x0_ + kb * w_)) * inv);
  }

 private:
  int wrap(long k) const {
    if (periodic_) {
      k %= n_;
      return static_cast<int>(k < 0 ? k + n_ : k);
    }
    return static_cast<int>(std::clamp<long>(k, 0, n_ - 1));
  }
  double x0_ = -0.5, w_ = 1;
  int n_ = 1;
  bool periodic_ = false;
};

}  // namespace granflux
