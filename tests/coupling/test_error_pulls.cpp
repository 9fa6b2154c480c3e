// Pull tests of the reported error bars: independent runs must scatter as their block-averaged
// errors say. Per value k, S_k = variance of the R runs' values, V_k = mean of their reported
// variances; the pooled ratio M = mean_k S_k / V_k is 1 for honest errors. Its standard error comes
// from a jackknife over the runs (independent, so the stripes' mutual correlations are accounted
// for); |M - 1| < 4 SE plus the blocking estimator's stated allowance is required, and that bound,
// the smallest variance misstatement the test could see, is printed beside M. With a known truth
// (an elastic box: T(x) = E/N exactly) the pulls z = (value - truth)/error themselves must have
// mean 0 and mean square 1, also within 4 jackknife errors. The measured family's imposed values
// are tested as compare makes them, with the run's jackknife pseudo-values.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "coupling/compare/measured_boundary.hpp"
#include "coupling/runs/simulation_run.hpp"
#include "particles/engine.hpp"

using namespace granflux;

namespace {
// values[r][k], errors[r][k]: run r, value k (zero-error entries are skipped).
struct Sample {
  std::vector<std::vector<double>> values, errors;
};

double variance_ratio(const Sample& s, const std::vector<int>& runs) {
  const size_t K = s.values[runs[0]].size();
  double sum = 0;
  int used = 0;
  for (size_t k = 0; k < K; ++k) {
    double mean = 0, v2 = 0;
    for (int r : runs) mean += s.values[r][k], v2 += s.errors[r][k] * s.errors[r][k];
    mean /= runs.size(), v2 /= runs.size();
    if (!(v2 > 0)) continue;
    double var = 0;
    for (int r : runs) var += std::pow(s.values[r][k] - mean, 2);
    sum += var / (runs.size() - 1) / v2, ++used;
  }
  return sum / used;
}

// A statistic of the runs with its jackknife error over them.
std::pair<double, double> jackknifed(int R,
                                     const std::function<double(const std::vector<int>&)>& stat) {
  std::vector<int> all(R);
  for (int r = 0; r < R; ++r) all[r] = r;
  const double full = stat(all);
  std::vector<double> loo(R);
  double mean = 0;
  for (int r = 0; r < R; ++r) {
    std::vector<int> rest;
    for (int q = 0; q < R; ++q)
      if (q != r) rest.push_back(q);
    loo[r] = stat(rest), mean += loo[r] / R;
  }
  double v = 0;
  for (double x : loo) v += (x - mean) * (x - mean);
  return {full, std::sqrt(v * (R - 1) / R)};
}

// Block averaging over 256 blocks has a bias of its own: a slow correlation not yet on the plateau
// lowers the error, a bounded integral in the series (q_x) raises it. Measured on these runs
// (docs/testing.md): variance ratios 0.62 to 1.33. The test allows 0.4 in the variance (about 20 %
// in the error) for it.
constexpr double kBlockingAllowance = 0.4;

void expect_honest(const char* what, const Sample& s) {
  const int R = static_cast<int>(s.values.size());
  const auto [M, se] =
      jackknifed(R, [&](const std::vector<int>& runs) { return variance_ratio(s, runs); });
  const double tolerance = 4 * se + kBlockingAllowance;
  std::printf(
      "%-26s scatter/reported variance %.3f ± %.3f (%d runs x %zu values; sees a misstatement > "
      "%.0f %%)\n",
      what, M, se, R, s.values[0].size(), 100 * tolerance);
  ::testing::Test::RecordProperty(fmt::format("variance_ratio_{}", what),
                                  fmt::format("{:.3f} ± {:.3f}", M, se));
  EXPECT_LT(std::abs(M - 1), tolerance) << what;
  // The test must at least see errors wrong by a factor 1.5 (variance by 2.25).
  EXPECT_LT(tolerance, 1.25) << what << ": too few runs for a useful test";
}

void add(Sample& s, size_t r, double value, double error) {
  if (s.values.size() <= r) s.values.resize(r + 1), s.errors.resize(r + 1);
  s.values[r].push_back(value), s.errors[r].push_back(error);
}

Scene driven_scene(unsigned long seed) {
  Scene s = parse_scene(R"(
[system]
N = 256
Lx = 20.0
Ly = 25.0
alpha = 0.9
[measure]
observers = ["n", "T", "q_kin", "q_int", "zeta", "p_xx"]
stripe_width = 1.25
)",
                        "pulls");
  s.simulation.seed = seed;
  return s;
}
}  // namespace

// The Fig. 2 system at alpha = 0.9: every profile, every global and the measured family's imposed
// values.
TEST(ErrorPulls, IndependentRunsScatterAsTheirErrorBarsSay) {
  const int R = 40;
  std::vector<std::string> profile_names = {"n", "T", "q_x", "zeta", "p_xx"};
  std::vector<Sample> profiles(profile_names.size());
  Sample globals, imposed;
  std::vector<std::string> global_names;
  for (int r = 0; r < R; ++r) {
    const RunData run = measure_in_memory(driven_scene(r + 1), 5000, 20, 256);
    const MeasuredProfiles& p = run.profiles;
    for (size_t f = 0; f < profile_names.size(); ++f)
      for (const BlockEstimate& b : p.profile(profile_names[f])->v)
        add(profiles[f], r, b.value, b.error);
    for (const MeasuredValue& g : p.globals)
      if (g.v[0].error > 0) {
        if (r == 0) global_names.push_back(g.name);
        add(globals, r, g.v[0].value, g.v[0].error);
      }
    const MeasuredBoundary mb = measured_boundary(run.scene, observed_with_samples(run));
    add(imposed, r, mb.T_left, mb.T_left_err);
    add(imposed, r, mb.T_right, mb.T_right_err);
    add(imposed, r, mb.disks, mb.disks_err);
  }
  for (size_t f = 0; f < profile_names.size(); ++f)
    expect_honest(profile_names[f].c_str(), profiles[f]);
  std::printf("globals: %s\n", fmt::format("{}", fmt::join(global_names, ", ")).c_str());
  expect_honest("globals", globals);
  expect_honest("measured family T, disks", imposed);
}

// An elastic box with elastic walls conserves E, so every stripe's T is E/N exactly, and q_x is
// zero.
TEST(ErrorPulls, PullsAgainstAKnownTruthAreStandardNormal) {
  const int R = 24;
  std::vector<std::vector<double>> zT(R), zq(R);
  for (int r = 0; r < R; ++r) {
    Scene s = parse_scene(R"(
[system]
N = 128
Lx = 16.0
Ly = 20.0
alpha = 1.0
[walls.left]
kind = "elastic"
[walls.right]
kind = "elastic"
[measure]
observers = ["n", "T", "q_kin", "q_int"]
stripe_width = 2.0
)",
                          "known-truth");
    s.simulation.seed = r + 1;
    SimulationRun run(s);
    run.plan_in_mean_free_times(50, 5, 256);
    run.run();
    const double T0 = run.engine().kinetic_energy() / s.N;
    const SimulationResult res = run.result();
    for (const BlockEstimate& b : res.profiles->profile("T")->v)
      zT[r].push_back((b.value - T0) / b.error);
    for (const BlockEstimate& b : res.profiles->profile("q_x")->v)
      zq[r].push_back(b.value / b.error);
  }
  for (const auto& [what, z] : {std::pair{"T - E/N", &zT}, std::pair{"q_x", &zq}}) {
    auto moment = [&](int power) {
      return [&, power](const std::vector<int>& runs) {
        double s = 0;
        int n = 0;
        for (int r : runs)
          for (double x : (*z)[r]) s += std::pow(x, power), ++n;
        return s / n;
      };
    };
    const auto [m1, e1] = jackknifed(R, moment(1));
    const auto [m2, e2] = jackknifed(R, moment(2));
    std::printf("%-8s pulls: mean %.3f ± %.3f, mean square %.3f ± %.3f (%d runs x %zu stripes)\n",
                what, m1, e1, m2, e2, R, (*z)[0].size());
    EXPECT_LT(std::abs(m1), 4 * e1) << what;
    if (z == &zT) {
      EXPECT_LT(std::abs(m2 - 1), 4 * e2) << what;
      EXPECT_LT(4 * e2, 1.0) << what << ": too few runs for a useful test";
    } else {
      // q_x in a closed elastic box is the time derivative of the bounded energy on one side of x:
      // its time average falls as 1/t, faster than any blocking can follow, so its error is an
      // upper bound.
      EXPECT_LT(m2, 1 + 4 * e2) << what;
    }
  }
}
