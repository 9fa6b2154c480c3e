// The replica-to-replica scatter of a replicated run as a balance check: for every global and every
// stripe of n, T and q_x, the replicas' values v_k +- s_k about their weighted mean m (weights
// 1/s_k^2) give chi2 = sum_k (v_k - m)^2 / s_k^2 with R - 1 degrees of freedom, and residual k has
// the variance s_k^2 - 1/sum(1/s^2). The pooled error bars stand on the same blocks, so a scatter
// beyond the replicas' own errors says they are not independent samples of one stationary state.
#pragma once
#include <vector>

#include "particles/profiles.hpp"

namespace granflux {

BalanceCheck replica_scatter(const std::vector<MeasuredProfiles>& replicas);

}  // namespace granflux
