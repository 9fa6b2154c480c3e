// Jackknife pseudo-values of the measured stripe profiles over G groups of a run's blocks,
// y_g = G theta - (G - 1) theta_(g): their sample covariance divided by G is the jackknife
// covariance of theta (Efron & Stein 1981), which carries every correlation between stripes and
// fields.
#pragma once
#include <array>
#include <string>
#include <vector>

namespace granflux {

struct RunData;

// The measured fields a comparison scores, in this order.
inline constexpr std::array<const char*, 5> kStripeFields = {"T", "n", "q_x", "zeta", "p_xx"};

struct StripeSamples {
  int groups = 0;  // 0: none (a synthetic or hand-made measurement; the diagonal errors are then
                   // all there is)
  // field[f][g][k]: pseudo-value of group g for field kStripeFields[f] in stripe k (empty when not
  // measured)
  std::array<std::vector<std::vector<double>>, kStripeFields.size()> field;
};

// groups = 0: 32, or fewer when the median over the stripes of the blocks where T's and n's errors
// plateau is smaller (blocks are independent there), at least 8 and at most the stored blocks; none
// for a run of fewer than 8 blocks. Throws InputError for a given number outside [8, blocks].
StripeSamples jackknife_samples(const RunData& run, int groups = 0);

}  // namespace granflux
