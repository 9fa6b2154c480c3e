// Block averaging on fixed series against textbook values to round-off: the standard error at level
// l is sigma_l = sqrt(sum (x - mean)^2 / ((nb - 1) nb)) over its nb block means (Bessel's
// correction), its own error sigma_l / sqrt(2 (nb - 1)); the plateau is pooled from the coarsest
// level down, with weights nb - 1, while the next finer sigma agrees with the pool within 2 of
// their combined errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "core/block_average.hpp"

using namespace granflux;

namespace {
BlockEstimate mean_of(const std::vector<double>& x) {
  BlockSeries bs(1);
  for (double v : x) bs.push(&v, 1.0);
  return bs.analyse([](const double* r, double d, double* out) { out[0] = r[0] / d; }, 1)[0];
}
}  // namespace

TEST(BlockAverageExact, BoundedIntegralHasNoErrorBeyondLevelZero) {
  // +1, -1, ...: 64 blocks, sigma_0 = 1/sqrt(63); every pair sums to 0, so levels 1 to 3 (32, 16, 8
  // blocks) have sigma 0 and form the plateau. The mean is exactly 0 and so is its error.
  std::vector<double> x;
  for (int k = 0; k < 64; ++k) x.push_back(k % 2 ? -1.0 : 1.0);
  const BlockEstimate e = mean_of(x);
  EXPECT_NEAR(e.value, 0.0, 1e-15);
  EXPECT_EQ(e.error, 0.0);
  EXPECT_EQ(e.blocks, 32);
  EXPECT_TRUE(e.converged);
}

TEST(BlockAverageExact, RisingCurvePoolsOnlyTheLevelsThatAgree) {
  // Eight runs of eight equal values (+1 four times, then -1): every level's block means are +-1,
  // so sigma_l = 1/sqrt(nb - 1): 1/sqrt(63), 1/sqrt(31), 1/sqrt(15), 1/sqrt(7). From the coarse
  // end: level 2 differs from 1/sqrt(7) by 0.1198 < 2 hypot(0.0471, 0.1010) = 0.2229 and joins
  // (pool 2/22); level 1 differs from sqrt(2/22) by 0.1219 > 2 hypot(0.0228, 0.0455) = 0.1017 and
  // does not. Two levels: no plateau.
  std::vector<double> x;
  for (int k = 0; k < 64; ++k) x.push_back((k / 8) % 8 < 4 ? 1.0 : -1.0);
  const BlockEstimate e = mean_of(x);
  EXPECT_NEAR(e.error, std::sqrt(2.0 / 22.0), 1e-14);
  EXPECT_EQ(e.blocks, 16);
  EXPECT_FALSE(e.converged);
}

TEST(BlockAverageExact, MovingAverageSeriesFollowsTheDefinition) {
  // x_k = u_k + u_{k-1} of a fixed uniform sequence (correlated at lag 1): sigma_l from its
  // textbook definition, then the pooling rule by hand, against the estimator.
  std::uint64_t state = 12345;
  auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5;
  };
  std::vector<double> x;
  double prev = uniform();
  for (int k = 0; k < 1024; ++k) {
    const double u = uniform();
    x.push_back(u + prev), prev = u;
  }
  std::vector<double> sigma, nbs;
  for (size_t m = 1; x.size() / m >= 8; m *= 2) {
    const size_t nb = x.size() / m;
    std::vector<double> means(nb, 0.0);
    double mean = 0;
    for (size_t b = 0; b < nb; ++b) {
      for (size_t k = b * m; k < (b + 1) * m; ++k) means[b] += x[k] / m;
      mean += means[b] / nb;
    }
    double ss = 0;
    for (double v : means) ss += (v - mean) * (v - mean);
    sigma.push_back(std::sqrt(ss / ((nb - 1.0) * nb))), nbs.push_back(nb);
    if (nb < 16) break;
  }
  size_t finest = sigma.size() - 1;
  double w = nbs[finest] - 1, pool = w * sigma[finest] * sigma[finest];
  while (finest > 0) {
    const double s = std::sqrt(pool / w),
                 d = sigma[finest - 1] / std::sqrt(2.0 * (nbs[finest - 1] - 1));
    if (std::abs(sigma[finest - 1] - s) > 2 * std::sqrt(d * d + s * s / (2 * w))) break;
    --finest, w += nbs[finest] - 1, pool += (nbs[finest] - 1) * sigma[finest] * sigma[finest];
  }
  ASSERT_GT(sigma[1], 1.2 * sigma[0]);  // the lag-1 correlation lifts level 1 above level 0
  const BlockEstimate e = mean_of(x);
  EXPECT_NEAR(e.error, std::sqrt(pool / w), 1e-12 * e.error);
  EXPECT_EQ(e.blocks, static_cast<int>(nbs[finest]));
  EXPECT_EQ(e.converged, sigma.size() - finest >= 3);
  std::printf("sigma per level:");
  for (double s : sigma) std::printf(" %.4g", s);
  std::printf("; plateau from %d blocks, error %.4g\n", e.blocks, e.error);
}

TEST(BlockAverageExact, UnequalDurationsWeightTheMeanByTime) {
  // Sums 1 over duration 1 and 6 over duration 2, ... : the value is total sum / total time.
  BlockSeries bs(1);
  double total = 0, time = 0;
  for (int k = 0; k < 16; ++k) {
    const double d = 1.0 + k % 2, s = (k % 3) * d;
    bs.push(&s, d);
    total += s, time += d;
  }
  const auto e =
      bs.analyse([](const double* r, double d, double* out) { out[0] = r[0] / d; }, 1)[0];
  EXPECT_NEAR(e.value, total / time, 1e-15);
}
