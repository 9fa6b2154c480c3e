// Block averaging on fixed series against textbook values to round-off: the standard error at level 0
// is sqrt(sum (x - mean)^2 / ((nb - 1) nb)) (Bessel's correction), the plateau rule picks the first
// level whose next two levels do not rise beyond two of their own errors, sigma / sqrt(2 (nb - 1)), and
// the error reported is the largest sigma from the chosen level on.
#include <gtest/gtest.h>

#include <cmath>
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

TEST(BlockAverageExact, AnticorrelatedSeriesReadsItsErrorAtLevelZero) {
  // +1, -1, ...: 64 blocks, mean 0, sum of squares 64. Level 1 holds pairs of mean 0 (sigma 0), so the
  // curve is flat from level 0: error sqrt(64 / (63 * 64)) = 1/sqrt(63), read at 64 blocks.
  std::vector<double> x;
  for (int k = 0; k < 64; ++k) x.push_back(k % 2 ? -1.0 : 1.0);
  const BlockEstimate e = mean_of(x);
  EXPECT_NEAR(e.value, 0.0, 1e-15);
  EXPECT_NEAR(e.error, 1.0 / std::sqrt(63.0), 1e-14);
  EXPECT_EQ(e.blocks, 64);
  EXPECT_TRUE(e.converged);
}

TEST(BlockAverageExact, PairedSeriesReadsItsErrorAtTheFirstPlateau) {
  // +1, +1, -1, -1, ...: level 0 sigma0 = 1/sqrt(63) = 0.1260; level 1 (32 pair means +-1) sigma1 =
  // 1/sqrt(31) = 0.1796, which rises beyond sigma0 + 2 sigma1/sqrt(62) = 0.1716; levels 2 and 3 hold
  // means 0. So the plateau starts at level 1 and the error is sigma1, read at 32 blocks.
  std::vector<double> x;
  for (int k = 0; k < 64; ++k) x.push_back((k / 2) % 2 ? -1.0 : 1.0);
  const BlockEstimate e = mean_of(x);
  EXPECT_NEAR(e.error, 1.0 / std::sqrt(31.0), 1e-14);
  EXPECT_EQ(e.blocks, 32);
  EXPECT_TRUE(e.converged);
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
  const auto e = bs.analyse([](const double* r, double d, double* out) { out[0] = r[0] / d; }, 1)[0];
  EXPECT_NEAR(e.value, total / time, 1e-15);
}
