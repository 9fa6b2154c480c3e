// Safeguarded Newton for phi p*(phi) = target on [0, phi_max): phi p* is increasing there.
#include "continuum/equation_of_state.hpp"

namespace granflux {

double EquationOfState::invert_phi(double P_over_T) const {
  const double target = area_fraction(1.0) * P_over_T;
  if (!(target > 0.0) || !std::isfinite(target)) return -1.0;
  double lo = 0.0, hi = phi_max();
  double phi = std::min(target, 0.5 * hi);
  for (int it = 0; it < 200; ++it) {
    double g = phi * pstar(phi) - target;
    if (g > 0) hi = phi; else lo = phi;
    double step = g / dphi_pstar(phi);
    double next = phi - step;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - phi) <= 1e-15 * std::max(phi, 1e-300) || hi - lo <= 1e-16 * hi) return next;
    phi = next;
  }
  return phi;
}

}  // namespace granflux
