// Wall boundary conditions fitted to a run (docs/design.md §5): the free parameters of a family
// (shared by both walls under symmetric driving, else per wall) that make the continuum T, n and
// q_x profiles best match the measured ones in the bulk, by weighted least squares (GSL
// multifit_nlinear, trust region, the boundary-value solve inside the residual, warm-started from
// the previous solve). eta and wall temperatures are fitted in log space (positive), jump lengths
// and wall layers linearly; errors from the covariance at the optimum (weights are the measured
// error bars, so it is not rescaled by chi^2/dof). A parameter whose error exceeds ten times its
// value (jump lengths and layers: ten times max(|l|, 0.1)) is not identified.
#pragma once
#include <string>
#include <vector>

#include "continuum/steady_solver.hpp"
#include "core/result_record.hpp"
#include "coupling/runs/run_data.hpp"

namespace granflux {

// A fitted wall parameter. Efficiencies and wall temperatures are fitted in log space (positive);
// jump lengths and wall layers linearly (they may reach 0 or change sign).
enum class BcParameter { Efficiency, WallTemperature, JumpLength, WallLayer };
inline bool fitted_linearly(BcParameter p) {
  return p == BcParameter::JumpLength || p == BcParameter::WallLayer;
}

struct BcFit {
  BoundaryFamily family = BoundaryFamily::ExactFlux;
  std::vector<std::string> names;  // eta, T, jump, layer, with _left/_right when per wall
  std::vector<BcParameter> kinds;  // one per name
  std::vector<double> values, errors;
  double chi2_dof = 0;
  int points = 0, solves = 0, iterations = 0;
  double seconds = 0;
  Scene fitted;                                               // the scene with the fitted boundary
  std::vector<double> x, residual_T, residual_n, residual_q;  // z per bulk stripe
  ResultRecord record() const;                                // `optimise-bc --json`
  void save(const std::string& path) const;                   // the fitted scene and /bc
};

// The families optimise_bc fits: flux-efficiency, temperature, temperature-jump, knudsen-layer.
std::vector<BoundaryFamily> fitted_families();
std::vector<std::string> fitted_family_names();
// The stripes a fit uses: fully reachable, centre within bulk * Lx/2 of the middle, all three
// errors > 0.
std::vector<int> bulk_fit_stripes(const Observed& obs, double Lx, double bulk);

// The residual profiles z = (measured - theory)/error of r.fitted's theory on `stripes` into r (x,
// residual_T, residual_n, residual_q); returns their chi^2.
double bulk_residuals(BcFit& r, const Observed& obs, const std::vector<int>& stripes,
                      const Guess* warm = nullptr);

// bulk: fraction of the box (centred) whose stripes enter the fit.
// per_wall: separate parameters for each wall even under symmetric driving.
// The solves use the scene's solver options with tol at most 1e-10.
BcFit optimise_bc(const Scene& scene, const Observed& obs, BoundaryFamily family, double bulk,
                  bool per_wall = false);

}  // namespace granflux
