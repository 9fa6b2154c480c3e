// Equation of state p = n T p*(phi), p* = 1 + (1 + alpha) phi chi(phi) (docs/design.md §4), and its
// inversion n(T, P) at fixed pressure with exact derivatives by the implicit-function theorem. A
// learnt closure multiplies p* by 1 + f(phi) (phi_correction.hpp).
#pragma once
#include <cmath>

#include "continuum/pair_correlation.hpp"
#include "continuum/phi_correction.hpp"
#include "core/units.hpp"

namespace granflux {

class EquationOfState {
 public:
  EquationOfState(double alpha, ChiKind chi) : alpha_(alpha), chi_(chi) {}

  template <class S>
  S pstar(const S& phi) const {
    S base = 1.0 + (1.0 + alpha_) * phi * chi<S>(chi_, phi);
    if (!correction_.active()) return base;
    return base * (1.0 + correction_.eval(phi));
  }
  // d(phi p*)/d phi
  template <class S>
  S dphi_pstar(const S& phi) const {
    S c = chi<S>(chi_, phi);
    S base = 1.0 + (1.0 + alpha_) * phi * c * (2.0 + phi * dlog_chi<S>(chi_, phi));
    if (!correction_.active()) return base;
    S p = 1.0 + (1.0 + alpha_) * phi * c;
    return base * (1.0 + correction_.eval(phi)) + phi * p * correction_.eval(phi, true);
  }
  // p* -> p* (1 + f(phi)) from now on.
  void correct_pstar(PhiCorrection f) { correction_ = std::move(f); }
  const PhiCorrection& pstar_correction() const { return correction_; }
  template <class S>
  S pressure(const S& n, const S& T) const {
    return n * T * pstar<S>(S(area_fraction(1.0)) * n);
  }

  double phi_max() const { return chi_phi_max(chi_); }
  double alpha() const { return alpha_; }
  ChiKind chi_kind() const { return chi_; }

  // phi with phi p*(phi) = (pi/4) P/T; returns a negative value if no root below phi_max exists.
  double invert_phi(double P_over_T) const;
  // Whether phi p*(phi) rises on [0, phi_max) (on a grid of 2000 points): P(n) at fixed T then has
  // one root. Always true without a correction.
  bool monotone() const;

  // n(T, P) as any scalar type: the root in double, then one Newton step in S, which carries the
  // exact first derivatives because the residual vanishes at the root.
  template <class S>
  S density(const S& T, const S& P, bool* ok) const {
    using std::isfinite;
    double target = value_of(P) / value_of(T);
    double phi = invert_phi(target);
    *ok = phi >= 0.0;
    if (!*ok) phi = 0.5 * phi_max();
    const double n0 = number_density(phi);
    S nS = S(n0);
    S resid = pressure<S>(nS, T) - P;
    double dpdn = value_of(T) * dphi_pstar<double>(phi);
    return nS - resid / dpdn;
  }

  // (d n / d T) at fixed P, as any scalar type in (n, T).
  template <class S>
  S dn_dT(const S& n, const S& T) const {
    S phi = S(area_fraction(1.0)) * n;
    return -n * pstar<S>(phi) / (T * dphi_pstar<S>(phi));
  }

 private:
  template <class S>
  static double value_of(const S& x) {
    if constexpr (std::is_arithmetic_v<S>) {
      return x;
    } else {
      return x.value();
    }
  }
  double invert_base(double t) const;
  double alpha_;
  ChiKind chi_;
  PhiCorrection correction_;
};

}  // namespace granflux
