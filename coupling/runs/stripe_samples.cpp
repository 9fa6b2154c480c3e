// Jackknife pseudo-values (see stripe_samples.hpp).
#include "coupling/runs/stripe_samples.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "core/error.hpp"
#include "coupling/runs/run_data.hpp"
#include "particles/measurement.hpp"

namespace granflux {

namespace {
// Groups at least as long as the blocks where T's and n's errors plateau (their median over the
// stripes, so that one stripe's noisy blocking curve does not decide), at most 32. q_x is left out:
// its curve falls to its plateau (the energy stored in a stripe telescopes over the run), so its
// plateau blocks say nothing about a correlation time (docs/design.md §7).
constexpr size_t kDefaultGroups = 32;
int default_groups(const RunData& run) {
  std::vector<int> plateau;
  for (const char* name : {"T", "n"})
    if (const MeasuredValue* m = run.profiles.profile(name))
      for (const auto& e : m->v)
        if (e.blocks > 0) plateau.push_back(e.blocks);
  size_t g = kDefaultGroups;
  if (!plateau.empty()) {
    std::nth_element(plateau.begin(), plateau.begin() + plateau.size() / 2, plateau.end());
    g = std::min<size_t>(g, static_cast<size_t>(plateau[plateau.size() / 2]));
  }
  return static_cast<int>(std::max<size_t>(g, 8));
}
}  // namespace

StripeSamples jackknife_samples(const RunData& run, int groups) {
  const int blocks = static_cast<int>(run.measurement->blocks().blocks());
  if (groups == 0 && blocks < 8)
    return {};  // too short for a covariance: the diagonal errors are all there is
  if (groups == 0) groups = std::min(default_groups(run), blocks);
  if (groups < 8 || groups > blocks)
    throw InputError(
        fmt::format("--groups {}: allowed 8 to the run's {} stored blocks ({})", groups, blocks,
                    blocks < 8 ? "too few: the run is too short for a covariance" : run.path));
  StripeSamples s;
  s.groups = groups;
  const Observed full = observed_from(run.profiles);
  const double G = groups;
  for (int g = 0; g < groups; ++g) {
    const Observed part = observed_without_group(run, g, groups);
    for (size_t f = 0; f < kStripeFields.size(); ++f) {
      const std::vector<double>&a = full.field(f), &b = part.field(f);
      if (a.empty()) continue;
      std::vector<double> y(a.size());
      for (size_t k = 0; k < a.size(); ++k) y[k] = G * a[k] - (G - 1) * b[k];
      s.field[f].push_back(std::move(y));
    }
  }
  return s;
}

}  // namespace granflux
