// Numbers printed with every solution: wall and centre values, global T0 against the paper's
// Eq. (1) and the homogeneous estimate (docs/design.md §4), and the conservation check
// q(x_R) - q(x_L) - integral zeta dx (3-point Gauss on the cubic interpolant, independent of the
// scheme).
#pragma once
#include "continuum/solve_report.hpp"
#include "core/scene.hpp"

namespace granflux {

class EnergyBalance;

struct Diagnostics {
  double T_center = 0, T_wall_left = 0, T_wall_right = 0;
  double n_center = 0, n_wall_left = 0, n_wall_right = 0, n_min = 0, n_max = 0, phi_max = 0;
  double T0_mean = 0;         // number-weighted mean temperature of the solution
  double T0_paper_eq1 = 0;    // paper Eq. (1)
  double T0_homogeneous = 0;  // (v/eps)^2 Z^2 / (pi lambda^2 chi^2)
  double q_left = 0, q_right = 0, integral_zeta = 0;
  double conservation_residual = 0;  // relative to (|q_L| + |q_R|)
};

double paper_eq1_temperature(double v_drive, double alpha, double lambda, double phi0);
double homogeneous_estimate(double v_drive, double alpha, double lambda, double phi0);

Diagnostics diagnose(const Scene& scene, const EnergyBalance& model, const SolveReport& rep);

}  // namespace granflux
