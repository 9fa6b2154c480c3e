// A measured run read back from its file (the scene, the measurement rebuilt from the stored
// blocks, the profiles analysed from them) and the measured profiles the coupling compares and
// fits.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/scene_edit.hpp"
#include "coupling/runs/stripe_samples.hpp"
#include "particles/profiles.hpp"
#include "particles/stripe_grid.hpp"

namespace granflux {

class Measurement;

// A measured run read back: the scene (verbatim text plus its --set overrides), the measurement
// rebuilt from the stored blocks, and the profiles analysed from them.
struct RunData {
  std::string path;
  Scene scene;
  std::shared_ptr<Measurement> measurement;
  MeasuredProfiles profiles;
};

// extra_overrides may only touch what does not change the simulated system (closure.*, solver.*,
// boundary.*); anything else is a mismatched scene and an InputError naming the key.
RunData load_run(const std::string& path, const std::vector<std::string>& extra_overrides = {});
// The run's scene with typed edits of closure.*, solver.* or boundary.* (the same rule as
// load_run).
Scene theory_scene(const RunData& run, const std::vector<SceneEdit>& edits);

// The measured profiles the coupling uses, per stripe, with their error bars (empty when not
// measured).
struct Observed {
  StripeGrid grid;
  std::vector<double> f;  // reachable fraction of each stripe
  std::vector<double> T, T_err, n, n_err, q, q_err, zeta, zeta_err, p, p_err;
  std::vector<double> anisotropy;  // T_xx/T_yy - 1 (empty when T_xx, T_yy were not measured)
  double T0 = 0, T0_err = 0, P = 0, P_err = 0;
  StripeSamples
      samples;  // jackknife pseudo-values for the covariance (none: the errors as independent)
  const std::vector<double>& field(size_t f) const;  // by index into kStripeFields
  const std::vector<double>& field_err(size_t f) const;
};
Observed observed_from(const MeasuredProfiles& p);
// With the jackknife pseudo-values over `groups` groups of the run's blocks (stripe_samples.hpp).
Observed observed_with_samples(const RunData& run, int groups = 0);
// Profiles of the run with blocks [b0, b1) left out (values only), for jackknife errors.
MeasuredProfiles profiles_without(const RunData& run, size_t b0, size_t b1);
// The run's stripes without group g of `groups` equal groups of its stored blocks (a jackknife
// sample).
Observed observed_without_group(const RunData& run, int g, int groups);

}  // namespace granflux
