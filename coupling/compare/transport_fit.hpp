// kappa and mu from measured profiles, as in the paper: q_x = -kappa dT/dx - mu dn/dx
// (docs/design.md §1 sign) with constant coefficients over a region, by weighted least squares.
// Gradients are central differences of neighbouring stripes, (T[k+1] - T[k-1])/(2 dx), their errors
// propagated as independent; the fit weights use the effective variance sigma_q^2 + kappa^2
// sigma_T'^2 + mu^2 sigma_n'^2 (errors in the regressors), iterated to convergence. Errors: from
// the weighted normal equations, and for runs also by a jackknife over blocks of the run (which
// carries every correlation). Identifiable alongside (T' and n' are nearly proportional at constant
// pressure): the same estimator on the closure's own noise-free solution (its bias), kappa_eff =
// -q/T' per stripe, and the amplitude fit q = -A kappa_cl(n,T) T' - B mu_cl(n,T) n' (A = B = 1: the
// closure holds).
#pragma once
#include <string>
#include <vector>

#include "core/result_record.hpp"
#include "core/scene.hpp"
#include "coupling/runs/run_data.hpp"

namespace granflux {

class Closure;

struct GradientData {
  std::vector<double> x, q, q_err, dT, dT_err, dn, dn_err;
  std::vector<int> stripe;  // the stripe of each point
  double h = 0;             // the central differences' span, twice the stripe width
  std::vector<double> T_err_stripes, n_err_stripes;  // per stripe of the grid
};

// Central differences at stripes whose neighbours are fully reachable; needs T, n and q_x.
GradientData gradients(const Observed& o);

// The jackknife error of an estimate from its G leave-one-group-out values theta_(g):
// sqrt((G - 1)/G sum (theta_(g) - mean)^2) (Efron & Stein 1981).
double jackknife_error(const std::vector<double>& leave_one_out);

struct TransportFit {
  std::string region;  // whole | inner (|x| < Lx/4) | outer
  int points = 0;
  double kappa = 0, mu = 0, kappa_err = 0, mu_err = 0, covariance = 0, correlation = 0;
  double condition = 0;  // of the weighted design matrix with unit columns
  double chi2_dof = 0;
  double kappa_jk_err = -1, mu_jk_err = -1;  // jackknife, when run blocks are available
  bool ill_conditioned = false;
  std::string warning;
  // |mu| above its error (the larger of normal equations and jackknife).
  bool mu_identifiable() const;
};

std::vector<std::string> fit_regions();
// require_gradients: refuse (InputError) when dT/dx and dn/dx both vanish within their errors.
TransportFit fit_transport(const GradientData& g, const std::string& region, double Lx,
                           bool require_gradients = true);
// The fit with a jackknife over `groups` groups of the run's blocks added.
TransportFit fit_transport(const RunData& run, const std::string& region, int groups = 16);

// Each closure (but `constant`) at the measured n(x), T(x) (kappa_loc, mu_loc; 0 where a stripe is
// not fully reachable) and at phi0 with the measured T0 (kappa0, mu0).
struct ClosureAtMeasured {
  std::string name, status;
  std::vector<double> kappa_loc, mu_loc;
  double kappa0 = 0, mu0 = 0;
};

// The closure's kappa, mu and their derivatives in n and T at the n, T of each point's stripe of o.
struct ClosurePoints {
  std::vector<double> kappa, mu, kappa_n, kappa_T, mu_n, mu_T;
};
ClosurePoints closure_at_points(const Closure& c, const Observed& o, const GradientData& g);

// q = -A kappa_cl T' - B mu_cl n' by the same weighted least squares (B is not defined where mu_cl
// n' vanishes at a point: then A alone). Weights and errors from the residuals' first-order
// covariance for independent stripe errors of q, T and n, which carries kappa_cl, mu_cl at the
// noisy n, T and the stripes neighbouring central differences share: errors by the sandwich N^-1
// X^T W V W X N^-1. Jackknife errors stay -1 here.
struct AmplitudeFit {
  int points = 0;
  double A = 0, A_err = 0, B = 0, B_err = 0, covariance = 0, correlation = 0, chi2_dof = 0;
  double A_jk_err = -1, B_jk_err = -1;
  bool B_defined = true;
};
AmplitudeFit fit_amplitudes(const GradientData& g, const ClosurePoints& c,
                            const std::string& region, double Lx);

// Per region: the fit on the closure's own noise-free stripe profile (run's stripes and error bars)
// against the closure's local values averaged over the region's points there, and the amplitude
// fits.
struct ClosureCheck {
  std::string region;
  bool solved = false;  // the closure's solution converged: the bias fields below are set
  double kappa_closure = 0,
         mu_closure = 0;             // <kappa_cl>, <mu_cl> over the region (closure's profile)
  double kappa_fit = 0, mu_fit = 0;  // the estimator on that profile
  double kappa_bias() const { return kappa_fit - kappa_closure; }
  double mu_bias() const { return mu_fit - mu_closure; }
  AmplitudeFit amplitude;          // on the run
  AmplitudeFit amplitude_closure;  // on the closure's profile: its A - 1, B - 1 are the bias
};

// kappa_eff = -q/T' at the points where |T'| > 2 sigma_T' (the others, and any not finite, left
// out), error from sigma_q and sigma_T' as independent; closure: kappa_cl + mu_cl n'/T' with the
// same n, T and gradients.
struct EffectiveConductivity {
  std::vector<double> x, value, error, closure;
  int left_out = 0;
};
EffectiveConductivity effective_conductivity(const GradientData& g, const ClosurePoints& c);

// One ClosureCheck per fit_regions() with `scene`'s closure against obs (no jackknife errors);
// warning says why the bias fields are missing (the closure's solution did not converge), else it
// is empty.
std::vector<ClosureCheck> closure_checks(const Scene& scene, const Observed& obs,
                                         std::string& warning);

}  // namespace granflux
