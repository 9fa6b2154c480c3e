// `granflux learn RUN...`: a closure learnt from measured runs, as corrections to a base closure
// (learnt_model.hpp). From the bulk stripes of every run: p*(phi, alpha) from p_xx/(n T), zeta from
// the measured zeta, kappa and mu from q_x = -kappa T' - mu n', each by the weighted least squares
// of learn_fit.hpp with the run's jackknife covariance; the basis size of each (and whether mu is
// learnt or kept at the base's) by cross-validation over runs. Dimensional analysis fixes the T
// dependence of hard disks (kappa ~ sqrt T, mu ~ T^{3/2}/n, zeta ~ n^2 T^{3/2} at fixed phi,
// alpha), so the corrections are functions of phi and alpha alone.
#pragma once
#include <string>
#include <vector>

#include "continuum/learnt_model.hpp"
#include "core/result_record.hpp"
#include "coupling/learn/learn_data.hpp"
#include "coupling/learn/learn_fit.hpp"

namespace granflux {

// With --mu auto, mu is learnt only where its correction and kappa's correlate at most this much
// (else their split is the runs' noise and kappa is learnt as an effective conductivity).
inline constexpr double kMaxKappaMuCorrelation = 0.95;

struct LearnOptions {
  std::string base = "garzo-dufty";
  double wall_layer = 2.0;  // stripes this close to a wall are not learnt from
  // Stripes with |T_xx/T_yy - 1| above this are not learnt from: the normal-stress difference is
  // a Burnett effect no local closure has.
  double max_anisotropy = 0.2;
  int groups = 0;  // jackknife groups (0: automatic, stripe_samples.hpp)
  int max_degree_phi = 5, max_degree_alpha = 3;
  double prior_width = 1.0;  // of each coefficient's Gaussian prior
  std::string mu = "auto";   // auto (cross-validation decides) | learnt | base
};

// One fitted function (p*, zeta, or kappa and mu together) and its cross-validation.
struct LearntReport {
  std::string name;  // pstar | zeta | transport
  int runs = 0, points = 0, parameters = 0;
  double chi2 = 0;  // with the estimated covariance
  int dof() const { return points - parameters; }
  double chi2_dof() const { return dof() > 0 ? chi2 / dof() : 0; }
  std::vector<CrossValidation> candidates;  // in the order tried
  int chosen = -1;                          // index into candidates
  std::string why;                          // of the choice, when not the lowest CV chi2
  bool errors_in_variables = false;  // the chosen fit's errors-in-variables correction applied
};

// Reduced coefficients against phi at one alpha: the learnt closure (with its standard error) and
// the published ones. p*, zeta* = zeta / (-2 sqrt(pi) n^2 T^{3/2}), kappa* = kappa / kappa0,
// mu* = mu n / (T kappa0), kappa0 = 2 sqrt(T/pi).
struct ReducedCurves {
  double alpha = 1;
  std::vector<double> phi;
  std::vector<std::string> closures;  // "learnt" first
  // [quantity][closure][phi]; quantities: pstar, zeta, kappa, mu
  std::vector<std::vector<std::vector<double>>> value;
  std::vector<std::vector<double>> learnt_error;  // [quantity][phi]
};
inline constexpr const char* kReducedQuantities[] = {"pstar", "zeta", "kappa", "mu"};

// The learnt closure's reduced coefficients beside jenkins-richman, garzo-dufty and elastic-enskog
// on 41 points of the learnt phi range, at each of `alphas`.
std::vector<ReducedCurves> reduced_curves(const LearntModel& model,
                                          const std::vector<double>& alphas);

struct LearnResult {
  LearntModel model;
  std::vector<LearntReport> reports;  // pstar, zeta, transport
  std::vector<ReducedCurves> curves;  // one per alpha learnt from
  std::vector<std::string> skipped;   // runs given but not learnt from, with the reason
  LearnOptions options;
  double seconds = 0;
  ResultRecord record() const;
  void save(const std::string& path) const;  // /learnt and /program
};

LearnResult learn_closure(const std::vector<LearnRun>& runs, const LearnOptions& options);
// Reads the runs (InputError naming a run that cannot be used) and learns.
LearnResult learn_closure(const std::vector<std::string>& run_paths, const LearnOptions& options);

}  // namespace granflux
