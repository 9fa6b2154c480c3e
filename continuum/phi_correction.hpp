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
  bool inside(double phi) const { return phi >= lo && phi <= hi; }
  double u_of(double phi) const { return 2 * (phi - lo) / (hi - lo) - 1; }

  // f(phi), or its derivative df/dphi when `slope`.
  template <class S>
  S eval(const S& phi, bool slope = false) const {
    double v;
    if constexpr (std::is_arithmetic_v<S>) {
      v = phi;
    } else {
      v = phi.value();
    }
    if (v < lo || v > hi) {
      const double e = v < lo ? -1.0 : 1.0;
      std::vector<double> P, dP;
      legendre<double>(e, c.size(), P, dP);
      double fe = 0, dfe = 0;
      for (size_t i = 0; i < c.size(); ++i) fe += c[i] * P[i], dfe += c[i] * dP[i];
      using std::tanh;
      const S t = tanh((2.0 * (phi - lo) / (hi - lo) - 1.0 - e) / kEdgeWidth);
      if (slope) return dfe * (1.0 - t * t) * (2.0 / (hi - lo));
      return fe + dfe * kEdgeWidth * t;
    }
    const S u = 2.0 * (phi - lo) / (hi - lo) - 1.0;
    std::vector<S> P, dP;
    legendre<S>(u, c.size(), P, dP);
    S f = S(0.0);
    for (size_t i = 0; i < c.size(); ++i) f += c[i] * (slope ? dP[i] * (2.0 / (hi - lo)) : P[i]);
    return f;
  }
};

}  // namespace granflux
