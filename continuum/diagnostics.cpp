// Global estimates and the conservation check.
#include "continuum/diagnostics.hpp"

#include <algorithm>
#include <cmath>

#include "continuum/energy_balance.hpp"
#include "core/units.hpp"

namespace granflux {

double paper_eq1_temperature(double v, double alpha, double lambda, double phi0) {
  const double eps = 1.0 - alpha * alpha;
  const double psi = std::sqrt(2.0) * henderson_chi(phi0) * lambda;
  const double b = 1.0 + std::sqrt(1.0 + (kPi / 2) * (kPi / 2) * eps * psi);
  return (v * v / (eps * eps)) * std::pow(2.0 / kPi, 3) / (psi * psi) * b * b;
}

double homogeneous_estimate(double v, double alpha, double lambda, double phi0) {
  const double eps = 1.0 - alpha * alpha;
  const double c = henderson_chi(phi0);
  const double Z = 1.0 + (1.0 + alpha) * phi0 * c;
  return (v / eps) * (v / eps) * Z * Z / (kPi * lambda * lambda * c * c);
}

Diagnostics diagnose(const Scene& scene, const EnergyBalance& model, const SolveReport& rep) {
  Diagnostics d;
  const Profiles& p = rep.profiles;
  if (!rep.converged || p.x.empty()) return d;
  d.T_wall_left = p.T.front();
  d.T_wall_right = p.T.back();
  d.n_wall_left = p.n.front();
  d.n_wall_right = p.n.back();
  d.n_min = *std::min_element(p.n.begin(), p.n.end());
  d.n_max = *std::max_element(p.n.begin(), p.n.end());
  d.phi_max = area_fraction(d.n_max);
  d.q_left = p.q.front();
  d.q_right = p.q.back();
  const double v = 0.5 * (scene.v_left() + scene.v_right());
  if (scene.alpha < 1.0 && v > 0.0) {
    d.T0_paper_eq1 = paper_eq1_temperature(v, scene.alpha, scene.line_density(), scene.phi0());
    d.T0_homogeneous = homogeneous_estimate(v, scene.alpha, scene.line_density(), scene.phi0());
  }
  // Centre values from the cubic Hermite interpolant (4th order), not a linear one between nodes.
  const double xi_centre = std::clamp((0.0 - model.x_of(0.0)) / model.length(), 0.0, 1.0);
  const LocalFields centre = model.fields(xi_centre, model.from_guess(rep.guess, {xi_centre})[0]);
  d.T_center = centre.T;
  d.n_center = centre.n;
  // 3-point Gauss-Legendre on a cubic interpolant between output points.
  const std::vector<double>& xi = rep.guess.xi;
  const double gx[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  std::vector<double> pts;
  for (size_t i = 0; i + 1 < xi.size(); ++i)
    for (double g : gx) pts.push_back(0.5 * (xi[i] + xi[i + 1]) + 0.5 * (xi[i + 1] - xi[i]) * g);
  std::vector<Vec4> ys = model.from_guess(rep.guess, pts);
  model.prefetch(ys, false);
  double zint = 0.0, nT = 0.0, nint = 0.0;
  for (size_t i = 0; i + 1 < xi.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      LocalFields f = model.fields(pts[3 * i + k], ys[3 * i + k]);
      const double w = gw[k] * 0.5 * (xi[i + 1] - xi[i]) * model.length();
      zint += w * f.zeta;
      nT += w * f.n * f.T;
      nint += w * f.n;
    }
  d.integral_zeta = zint;
  d.T0_mean = nint > 0 ? nT / nint : 0.0;
  const double scale = std::abs(d.q_left) + std::abs(d.q_right);
  d.conservation_residual = scale > 0 ? (d.q_right - d.q_left - zint) / scale : 0.0;
  return d;
}

}  // namespace granflux
