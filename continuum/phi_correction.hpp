// A smooth factor 1 + f(phi) on one coefficient of a base closure: f = sum_i c_i P_i(u), Legendre
// polynomials in u = 2 (phi - lo)/(hi - lo) - 1 on the range [lo, hi] it was learnt on. Outside
// that range f levels off from its edge e = -1 or 1: f(e) + f'(e) w tanh((u - e)/w), w = 0.2, so
// that f is bounded (a learnt correction is not extrapolated) and once differentiable (a held
// value's kink makes the collocation solver refine its mesh without end).
#pragma once
#include <cmath>
#include <type_traits>
#include <vector>

namespace granflux {

// P_0..P_{n-1}(u) and their derivatives by the three-term recurrences.
template <class S>
void legendre(const S& u, size_t n, std::vector<S>& P, std::vector<S>& dP) {
  P.assign(n, S(0.0)), dP.assign(n, S(0.0));
  if (n == 0) return;
  P[0] = S(1.0);
  if (n > 1) P[1] = u, dP[1] = S(1.0);
  for (size_t k = 1; k + 1 < n; ++k) {
    const double kk = static_cast<double>(k);
    P[k + 1] = ((2 * kk + 1) * u * P[k] - kk * P[k - 1]) / (kk + 1);
    dP[k + 1] = dP[k - 1] + (2 * kk + 1) * P[k];
  }
}

struct PhiCorrection {
  static constexpr double kEdgeWidth = 0.2;  // in u: how far past an edge f still changes
  double lo = 0, hi = 1;
  std::vector<double> c;  // empty: no correction (the base coefficient, bit for bit)

  bool active() const { return !c.empty(); }

  // f(phi), or its derivative df/dphi when `slope`.
  template <class S>
  S eval(const S& phi, bool slope = false) const {
    double v;
    if constexpr (std::is_arithmetic_v<S>) {
      v = phi;
    } else {
      v = phi.value();
    }
    const double scale = 2.0 / (hi - lo);
    if (v < lo || v > hi) {
      const double e = v < lo ? -1.0 : 1.0;
      const double fe = series<double>(e, false, 1.0), dfe = series<double>(e, true, 1.0);
      using std::tanh;
      const S t = tanh((2.0 * (phi - lo) / (hi - lo) - 1.0 - e) / kEdgeWidth);
      if (slope) return dfe * (1.0 - t * t) * scale;
      return fe + dfe * kEdgeWidth * t;
    }
    return series<S>(2.0 * (phi - lo) / (hi - lo) - 1.0, slope, scale);
  }

 private:
  // sum_i c_i P_i(u), or sum_i c_i P_i'(u) scale, by the recurrences of legendre() without
  // storing the P_i (this runs in the solver's residual at every point).
  template <class S>
  S series(const S& u, bool slope, double scale) const {
    if (c.empty()) return S(0.0);
    S p0(1.0), p1 = u, d0(0.0), d1(1.0);
    S f = c[0] * (slope ? d0 * scale : p0);
    if (c.size() > 1) f += c[1] * (slope ? d1 * scale : p1);
    for (size_t k = 1; k + 1 < c.size(); ++k) {
      const double kk = static_cast<double>(k);
      const S p2 = ((2 * kk + 1) * u * p1 - kk * p0) / (kk + 1);
      const S d2 = d0 + (2 * kk + 1) * p1;
      f += c[k + 1] * (slope ? d2 * scale : p2);
      p0 = p1, p1 = p2, d0 = d1, d1 = d2;
    }
    return f;
  }
};

}  // namespace granflux
