// phi p*(phi) = t on [0, phi_max): with chi = N/D this is h(phi) = D (phi - t) + (1 + alpha) phi^2
// N = 0, a low-order polynomial without the pole of chi, solved by Newton inside a bracket (2-7
// steps). With a correction 1 + f(phi) the same root starts a bracketed Newton on phi p*(phi) - t.
#include "continuum/equation_of_state.hpp"

namespace granflux {

double EquationOfState::invert_phi(double P_over_T) const {
  const double t = area_fraction(1.0) * P_over_T;
  if (!(t > 0.0) || !std::isfinite(t)) return -1.0;
  double phi = invert_base(t);
  if (!correction_.active()) return phi;
  double lo = 0.0, hi = phi_max();
  for (int it = 0; it < 200; ++it) {
    const double g = phi * pstar(phi) - t, dg = dphi_pstar(phi);
    if (g > 0)
      hi = phi;
    else
      lo = phi;
    double next = phi - g / dg;
    if (!(next > lo && next < hi) || !std::isfinite(next)) next = 0.5 * (lo + hi);
    if (std::abs(next - phi) <= 1e-13 * phi) return next;
    phi = next;
  }
  return std::abs(phi * pstar(phi) - t) <= 1e-10 * t ? phi : -1.0;
}

bool EquationOfState::monotone() const {
  if (!correction_.active()) return true;
  const int n = 2000;
  for (int i = 0; i < n; ++i)
    if (!(dphi_pstar((i + 0.5) / n * phi_max()) > 0)) return false;
  return true;
}

double EquationOfState::invert_base(double t) const {
  const double c = 1.0 + alpha_;
  double lo = 0.0, hi = phi_max();
  double phi = std::min(t / (1.0 + c * t), 0.5 * hi);
  for (int it = 0; it < 200; ++it) {
    const ChiFraction f = chi_fraction(chi_, phi);
    const double h = f.D * (phi - t) + c * phi * phi * f.N;
    const double dh = f.dD * (phi - t) + f.D + c * (2.0 * phi * f.N + phi * phi * f.dN);
    const double next = phi - h / dh;
    if (std::abs(next - phi) <= 1e-13 * phi) return next;
    if (h > 0)
      hi = phi;
    else
      lo = phi;
    phi = (next >= lo && next <= hi) ? next : 0.5 * (lo + hi);
  }
  return phi;
}

}  // namespace granflux
