// Pair correlation at contact chi(phi) for hard disks (docs/design.md §6).
// Henderson (1975): chi_H = (1 - 7 phi/16)/(1 - phi)^2. "divergent": Henderson up to phi_f, then
// a + b/(phi_c - phi) (the free-volume divergence after Torquato 1995), with a, b making chi and
// d chi/d phi continuous at phi_f so that profiles stay smooth -- constants UNVERIFIED.
#pragma once
#include <string>

#include "core/choices.hpp"

namespace granflux {

inline constexpr double kDivergentFreezing = 0.69;  // phi_f, unverified
inline constexpr double kDivergentJamming = 0.82;   // phi_c, unverified

const char* chi_description(ChiKind k);

// Largest area fraction at which chi is finite (the equation of state diverges there).
inline double chi_phi_max(ChiKind k) { return k == ChiKind::Henderson ? 1.0 : kDivergentJamming; }

template <class S>
S henderson_chi(const S& phi) {
  return (1.0 - 7.0 * phi / 16.0) / ((1.0 - phi) * (1.0 - phi));
}

// Coefficients of the divergent branch: b/(phi_c - phi_f)^2 = chi_H'(phi_f), a + b/(phi_c - phi_f)
// = chi_H(phi_f).
struct DivergentBranch {
  double a, b;
};
inline DivergentBranch divergent_branch() {
  const double pf = kDivergentFreezing, gap = kDivergentJamming - kDivergentFreezing;
  const double c = henderson_chi(pf);
  const double dc = c * (-(7.0 / 16.0) / (1.0 - 7.0 * pf / 16.0) + 2.0 / (1.0 - pf));
  const double b = dc * gap * gap;
  return {c - b / gap, b};
}

template <class S>
S chi(ChiKind k, const S& phi) {
  if (k == ChiKind::Divergent && phi > kDivergentFreezing) {
    static const DivergentBranch d = divergent_branch();
    return d.a + d.b / (kDivergentJamming - phi);
  }
  return henderson_chi(phi);
}

// d ln chi / d phi, exact.
template <class S>
S dlog_chi(ChiKind k, const S& phi) {
  if (k == ChiKind::Divergent && phi > kDivergentFreezing) {
    static const DivergentBranch d = divergent_branch();
    const S gap = kDivergentJamming - phi;
    return d.b / (gap * (d.a * gap + d.b));
  }
  return -(7.0 / 16.0) / (1.0 - 7.0 * phi / 16.0) + 2.0 / (1.0 - phi);
}

// chi = N/D with D > 0 below phi_max and N, D without poles, with derivatives: lets the equation of
// state be inverted as the smooth equation D (phi - t) + (1 + alpha) phi^2 N = 0.
struct ChiFraction {
  double N, dN, D, dD;
};
inline ChiFraction chi_fraction(ChiKind k, double phi) {
  if (k == ChiKind::Divergent && phi > kDivergentFreezing) {
    static const DivergentBranch d = divergent_branch();
    return {d.a * (kDivergentJamming - phi) + d.b, -d.a, kDivergentJamming - phi, -1.0};
  }
  return {1.0 - 7.0 * phi / 16.0, -7.0 / 16.0, (1.0 - phi) * (1.0 - phi), -2.0 * (1.0 - phi)};
}

}  // namespace granflux
