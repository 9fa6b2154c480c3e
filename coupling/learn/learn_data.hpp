// What `granflux learn` reads from one run: at each bulk stripe the measured T, n, q_x, zeta, p_xx
// and the central-difference gradients T', n', as the run's mean and as its G leave-one-group-out
// values (jackknife over blocks), so that any function of them has jackknife pseudo-values
// G F(mean) - (G - 1) F(leave-one-out) and their covariance (Efron & Stein 1981).
#pragma once
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "coupling/runs/run_data.hpp"

namespace granflux {

struct StripeState {
  double x = 0, T = 0, n = 0, q = 0, zeta = 0, p = 0, dT = 0, dn = 0;
};

struct LearnRun {
  std::string path, fingerprint;  // fingerprint: of the run's scene (same scene and seed: same run)
  Scene scene;
  std::vector<StripeState> mean;              // per used stripe
  std::vector<std::vector<StripeState>> loo;  // [g][stripe]: leave group g out
  std::string skipped;  // why no stripe is used (mean empty): too anisotropic everywhere
  int groups() const { return static_cast<int>(loo.size()); }
};

// The fingerprint of a run by its scene (text and overrides: seed and budget included).
std::string run_fingerprint(const Scene& scene);

// Stripes at least wall_layer from both walls whose neighbours are fully reachable (for T', n')
// and whose normal-stress anisotropy |T_xx/T_yy - 1| is at most max_anisotropy (where a local
// closure can hold; not tested when T_xx, T_yy were not measured); a run with fewer than 3 such
// stripes comes back without stripes and with `skipped` saying why. InputError without measured
// T, n, q_x, zeta and p_xx, with fewer than 8 stored blocks, or fewer than 3 bulk stripes.
LearnRun learn_run(const RunData& run, double wall_layer, int groups = 0,
                   double max_anisotropy = 1e300);
// The same from measured stripes with jackknife pseudo-values (synthetic data: tests).
LearnRun learn_run(const Scene& scene, const Observed& obs, double wall_layer,
                   const std::string& path = "synthetic", double max_anisotropy = 1e300);

}  // namespace granflux
