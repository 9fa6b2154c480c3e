// A null test of the error model on real runs: on a symmetrically driven box T(x) - T(-x), n(x) -
// n(-x) and q_x(x) + q_x(-x) vanish, so their chi^2 with the jackknife covariance
// (coupling/compare/chi2_test.hpp) must follow its null distribution. Usage: bench_symmetry_null
// GROUPS RUN.h5 ... (one line per run).
#include <fmt/format.h>

#include <cstdlib>
#include <exception>

#include "coupling/compare/chi2_test.hpp"
#include "coupling/runs/run_data.hpp"

using namespace granflux;

int main(int argc, char** argv) try {
  if (argc < 3) {
    fmt::print(stderr, "usage: bench_symmetry_null GROUPS RUN.h5 ...\n");
    return 2;
  }
  const int groups = std::atoi(argv[1]);
  fmt::print("{:<28} {:>6}  {}\n", "run", "groups", "field: p-value, chi2/dof");
  for (int a = 2; a < argc; ++a) {
    const RunData run = load_run(argv[a]);
    const Observed o = observed_with_samples(run, groups);
    const int K = o.grid.size(), G = o.samples.groups;
    std::string line;
    for (size_t f : {0, 1, 2}) {  // T, n, q_x: symmetric, symmetric, antisymmetric
      const double sign = f == 2 ? 1.0 : -1.0;
      Chi2Problem pr;
      pr.r.resize(K / 2), pr.P = Eigen::MatrixXd::Zero(K / 2, K), pr.Y.resize(G, K),
                          pr.sigma.resize(K);
      for (int k = 0; k < K / 2; ++k) {
        pr.r(k) = o.field(f)[K - 1 - k] + sign * o.field(f)[k];
        pr.P(k, K - 1 - k) = 1, pr.P(k, k) = sign;
      }
      for (int k = 0; k < K; ++k) {
        pr.sigma(k) = o.field_err(f)[k];
        for (int g = 0; g < G; ++g) pr.Y(g, k) = o.samples.field[f][g][k];
      }
      const Chi2Result r = chi2_test(pr, 400, 1);
      line += fmt::format("  {}: {:.3f}, {:.2f}", kStripeFields[f], r.p_value, r.chi2_dof());
    }
    fmt::print("{:<28} {:>6} {}\n", argv[a], G, line);
  }
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "bench_symmetry_null: {}\n", e.what());
  return 2;
}
