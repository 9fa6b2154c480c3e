// A smooth factor 1 + f(phi) on one coefficient of a base closure: f = sum_i c_i P_i(u), Legendre
// polynomials in u = 2 (phi - lo)/(hi - lo) - 1 on the range [lo, hi] it was learnt on. Outside
// that range f is held at its edge value (and df/dphi = 0): a learnt correction is not
// extrapolated.
#pragma once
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
    if (v < lo || v > hi) {  // held at the edge: a constant (no derivative)
      if (slope) return S(0.0);
      std::vector<double> P, dP;
      legendre<double>(v < lo ? -1.0 : 1.0, c.size(), P, dP);
      double f = 0;
      for (size_t i = 0; i < c.size(); ++i) f += c[i] * P[i];
      return S(f);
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
