// Pair correlation at contact chi(phi) for hard disks (DESIGN.md §6).
// Henderson (1975): chi_H = (1 - 7 phi/16)/(1 - phi)^2. "divergent": Henderson up to phi_f, then
// chi_H(phi_f) (phi_c - phi_f)/(phi_c - phi), after Torquato (1995) -- constants UNVERIFIED.
#pragma once
#include <string>

namespace granflux {

enum class ChiKind { Henderson, Divergent };

inline constexpr double kDivergentFreezing = 0.69;  // phi_f, unverified
inline constexpr double kDivergentJamming = 0.82;   // phi_c, unverified

ChiKind chi_kind_from_name(const std::string& name);
const char* chi_description(ChiKind k);

// Largest area fraction at which chi is finite (the equation of state diverges there).
inline double chi_phi_max(ChiKind k) { return k == ChiKind::Henderson ? 1.0 : kDivergentJamming; }

template <class S>
S henderson_chi(const S& phi) {
  return (1.0 - 7.0 * phi / 16.0) / ((1.0 - phi) * (1.0 - phi));
}

template <class S>
S chi(ChiKind k, const S& phi) {
  if (k == ChiKind::Divergent && phi > kDivergentFreezing) {
    const double cf = henderson_chi(kDivergentFreezing);
    return cf * (kDivergentJamming - kDivergentFreezing) / (kDivergentJamming - phi);
  }
  return henderson_chi<S>(phi);
}

// d ln chi / d phi, exact.
template <class S>
S dlog_chi(ChiKind k, const S& phi) {
  if (k == ChiKind::Divergent && phi > kDivergentFreezing) return 1.0 / (kDivergentJamming - phi);
  return -(7.0 / 16.0) / (1.0 - 7.0 * phi / 16.0) + 2.0 / (1.0 - phi);
}

}  // namespace granflux
