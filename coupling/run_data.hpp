// A measured run read back from its HDF5 file: the scene (verbatim text plus its --set overrides), the
// measurement rebuilt from the stored blocks, and the profiles analysed from them.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "particles/measurement.hpp"
#include "particles/profiles.hpp"

namespace granflux {

struct RunData {
  std::string path;
  Scene scene;
  std::shared_ptr<Measurement> measurement;
  MeasuredProfiles profiles;
};

// extra_overrides may only touch what does not change the simulated system (closure.*, solver.*,
// boundary.*); anything else is a mismatched scene and an InputError naming the key.
RunData load_run(const std::string& path, const std::vector<std::string>& extra_overrides = {});

// The measured profiles the coupling uses, per stripe, with their error bars (empty when not measured).
struct Observed {
  StripeGrid grid;
  std::vector<double> f;  // reachable fraction of each stripe
  std::vector<double> T, T_err, n, n_err, q, q_err, zeta, zeta_err, p, p_err;
  double T0 = 0, T0_err = 0, P = 0, P_err = 0;
};
Observed observed_from(const MeasuredProfiles& p);
// Profiles of the run with blocks [b0, b1) left out (values only), for jackknife errors.
MeasuredProfiles profiles_without(const RunData& run, size_t b0, size_t b1);

}  // namespace granflux
