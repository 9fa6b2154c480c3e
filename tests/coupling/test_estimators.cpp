// The statistics and file layers on fixed inputs: the jackknife of a linear estimator equals
// s/sqrt(n) exactly, and the stripes' jackknife pseudo-values of a density are its group means; the
// measured family's edge temperature and its error from known weights
// (-1, 7, 7, -1)/12; and the run file's per-wall datasets of an asymmetric box (a driven left wall,
// an elastic right one: no energy can enter on the right) written and read back on the right side.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "core/h5file.hpp"
#include "coupling/compare/measured_boundary.hpp"
#include "coupling/compare/transport_fit.hpp"
#include "coupling/runs/run_data.hpp"
#include "coupling/runs/run_paths.hpp"
#include "coupling/runs/run_setup.hpp"
#include "coupling/runs/simulation_file.hpp"
#include "coupling/runs/simulation_run.hpp"
#include "coupling/runs/stripe_samples.hpp"
#include "particles/measurement.hpp"
#include "particles/profiles.hpp"
#include "tests/coupling/synthetic_runs.hpp"

using namespace granflux;

TEST(Estimators, JackknifeOfTheMeanIsTheStandardError) {
  const std::vector<double> x = {0.3, 1.7, -0.4, 2.2, 0.9, 1.1, -1.3, 0.6, 0.05, 1.45};
  const double n = static_cast<double>(x.size()), sum = std::accumulate(x.begin(), x.end(), 0.0),
               mean = sum / n;
  double ss = 0;
  for (double v : x) ss += (v - mean) * (v - mean);
  std::vector<double> loo;
  for (double v : x) loo.push_back((sum - v) / (n - 1));
  EXPECT_NEAR(jackknife_error(loo), std::sqrt(ss / (n - 1) / n), 1e-15);
}

TEST(Estimators, MeasuredFamilyEdgeTemperatureFromKnownWeights) {
  // Constant n and errors: T at the edge is sum w_i T_i with w = (-1, 7, 7, -1)/12 of the four
  // nearest stripes, and its error sigma sqrt(sum w^2) = sigma 10/12.
  const Scene s = synthetic_runs::fig2_scene(0.9);
  Observed o;
  o.grid = StripeGrid(s.Lx, 20, false);
  const double sigma = 2e-5;
  for (int k = 0; k < 20; ++k) {
    o.f.push_back(1.0);
    o.T.push_back(0.005 + 1e-4 * k * k), o.T_err.push_back(sigma);
    o.n.push_back(0.5), o.n_err.push_back(1e-3);
  }
  const MeasuredBoundary m = measured_boundary(s, o);  // x_left = -Lx/4 = -5: the edge of stripe 5
  ASSERT_EQ(m.first, 5);
  const double w[4] = {-1.0 / 12, 7.0 / 12, 7.0 / 12, -1.0 / 12};
  double T = 0;
  for (int i = 0; i < 4; ++i) T += w[i] * o.T[3 + i];
  EXPECT_NEAR(m.T_left, T, 1e-15);
  EXPECT_NEAR(m.T_left_err, sigma * 10.0 / 12.0, 1e-18);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(m.dT[0][3 + i], w[i], 1e-15);
  // The disks between the edges: the stripes' n times their area; their error from the n errors.
  EXPECT_NEAR(m.disks, 0.5 * 10 * s.Ly, 1e-9);
  EXPECT_NEAR(m.disks_err, 1e-3 * s.Ly * std::sqrt(10.0), 1e-12);
}

TEST(Estimators, MeasuredFamilyErrorsFromPseudoValuesKeepTheCorrelations) {
  // Four jackknife groups whose T moves by +-a in every stripe at once and n by +-b: the edge T
  // moves by
  // +-a (its weights sum to 1), so its error is sqrt(4 a^2 / (3 * 4)) = a/sqrt(3), not the
  // independent a sqrt(sum w^2); the disks move by +-b times the 10 stripes' area, error 10 b Ly /
  // sqrt(3).
  const Scene s = synthetic_runs::fig2_scene(0.9);
  Observed o;
  o.grid = StripeGrid(s.Lx, 20, false);
  for (int k = 0; k < 20; ++k) {
    o.f.push_back(1.0);
    o.T.push_back(0.005 + 1e-4 * k * k), o.T_err.push_back(1.0);
    o.n.push_back(0.5), o.n_err.push_back(1.0);
  }
  const double a = 3e-4, b = 2e-3, sign[4] = {1, -1, 1, -1};
  o.samples.groups = 4;
  for (int g = 0; g < 4; ++g) {
    std::vector<double> T = o.T, n = o.n;
    for (int k = 0; k < 20; ++k) T[k] += sign[g] * a, n[k] += sign[g] * b;
    o.samples.field[0].push_back(T), o.samples.field[1].push_back(n);
  }
  const MeasuredBoundary m = measured_boundary(s, o);
  EXPECT_NEAR(m.T_left_err, a / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(m.T_right_err, a / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(m.disks_err, 10 * b * s.Ly / std::sqrt(3.0), 1e-12);
}

TEST(Estimators, PerWallDatasetsOfAnAsymmetricBoxKeepTheirSides) {
  const Scene s = parse_scene(R"([system]
N = 64
Lx = 10.0
Ly = 10.0
alpha = 0.9
[walls.left]
kind = "sawtooth"
[walls.right]
kind = "elastic"
[simulation]
collisions = 30000
sample_interval = 0.5
[measure]
observers = "all"
warmup = 2.0
)",
                              "asymmetric");
  SimulationRun run(s);
  run.run();
  const std::string path = ::testing::TempDir() + "granflux_asymmetric.h5";
  run.write(path, run.result());
  const H5File f(path, H5File::Mode::Read);
  const TimeSeries ts = read_series(f, run_paths::kTimeseries);
  ASSERT_GT(ts.time.size(), 2u);
  ASSERT_EQ(ts.wall_left.size(), ts.time.size());
  ASSERT_EQ(ts.wall_right.size(), ts.time.size());
  EXPECT_GT(ts.wall_left.back(), 0.0);   // the sawtooth delivers energy
  EXPECT_EQ(ts.wall_right.back(), 0.0);  // an elastic wall cannot
  // The datasets by their names, as any other reader (h5py) takes them.
  const std::string g = run_paths::kTimeseries;
  EXPECT_EQ(f.read(g + "/wall_energy_right").back(), 0.0);
  EXPECT_GT(f.read(g + "/wall_energy_left").back(), 0.0);
  const RunData r = load_run(path);
  const MeasuredValue* left = r.profiles.global("wall_power_left");
  const MeasuredValue* right = r.profiles.global("wall_power_right");
  ASSERT_TRUE(left && right);
  EXPECT_GT(left->v[0].value, 0.0);
  EXPECT_EQ(right->v[0].value, 0.0);
}

TEST(Estimators, JackknifePseudoValuesOfADensityAreItsGroupMeans) {
  // n is linear in the block sums: with equal groups, the pseudo-values G theta - (G - 1) theta_(g)
  // deviate from their mean exactly as the groups' own means do (a partial last block shifts both
  // means alike). The group means come from the blocks of each group alone.
  SimulationRun run(parse_scene(R"([system]
N = 64
Lx = 10.0
Ly = 10.0
alpha = 0.9
[simulation]
collisions = 60000
sample_interval = 0.5
[measure]
observers = ["n", "T"]
warmup = 2.0
)",
                                "jackknife"));
  run.run();
  const std::string path = ::testing::TempDir() + "granflux_jackknife.h5";
  run.write(path, run.result());
  const RunData r = load_run(path);
  const size_t nb = r.measurement->blocks().blocks();
  int G = 0;
  for (size_t g = 8; g <= nb / 2 && !G; ++g)
    if (nb % g == 0) G = static_cast<int>(g);
  if (!G) GTEST_SKIP() << nb << " blocks have no divisor in [8, blocks/2]";
  const StripeSamples s = jackknife_samples(r, G);
  const size_t per = nb / static_cast<size_t>(G);
  std::vector<std::vector<double>> m(G);
  for (int g = 0; g < G; ++g) {
    Measurement only = *r.measurement;
    only.replace_blocks(r.measurement->blocks().without((g + 1) * per, nb).without(0, g * per));
    m[g] = observed_from(analyse_measurement(only, {symmetric_driving(r.scene), false, false})).n;
  }
  const size_t K = m[0].size();
  for (size_t k = 0; k < K; ++k) {
    double ym = 0, mm = 0;
    for (int g = 0; g < G; ++g) ym += s.field[1][g][k] / G, mm += m[g][k] / G;
    for (int g = 0; g < G; ++g)
      EXPECT_NEAR(s.field[1][g][k] - ym, m[g][k] - mm, 1e-9 * std::abs(mm))
          << "stripe " << k << " group " << g;
  }
}
