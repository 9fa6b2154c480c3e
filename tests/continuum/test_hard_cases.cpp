// The solver's hard-case grid: alpha 0.5..0.9999, phi0 0.001..0.6, Lx 5..1e4, asymmetric
// walls. Every point converges or fails with a named cause; no NaN or Inf in any converged profile.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "continuum/steady_solver.hpp"
#include "core/units.hpp"

using namespace granflux;

namespace {
struct Case {
  double alpha, phi0, Lx, v_right_factor;
  const char* chi = "henderson";
};
std::string name(const Case& c) {
  return fmt::format("a{}_phi{}_Lx{}_vr{}_{}", c.alpha, c.phi0, c.Lx, c.v_right_factor, c.chi);
}
std::vector<Case> grid() {
  std::vector<Case> g;
  for (double a : {0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.99, 0.999, 0.9999})
    g.push_back({a, 0.4, 20, 1});
  for (double phi : {0.001, 0.01, 0.1, 0.3, 0.5, 0.6})
    for (double a : {0.6, 0.9, 0.99}) g.push_back({a, phi, 20, 1});
  for (double L : {5.0, 50.0, 500.0, 10000.0})
    for (double a : {0.9, 0.99}) g.push_back({a, 0.05, L, 1});
  for (double f : {0.0, 0.3}) g.push_back({0.9, 0.4, 20, f});
  // The same grid with the chi that diverges below close packing.
  const size_t n = g.size();
  for (size_t i = 0; i < n; ++i) {
    Case c = g[i];
    c.chi = "divergent";
    g.push_back(c);
  }
  return g;
}
}  // namespace

class HardCases : public ::testing::TestWithParam<Case> {};
TEST_P(HardCases, ConvergesOrNamesTheCause) {
  const Case c = GetParam();
  const double Ly = 25.0;
  const long N = std::max(1L, std::lround(c.phi0 * 4.0 * c.Lx * Ly / kPi));
  std::vector<std::string> o = {
      fmt::format("system.N={}", N), fmt::format("system.Lx={:.17g}", c.Lx),
      fmt::format("system.alpha={:.17g}", c.alpha),
      fmt::format("walls.right.v_drive={:.17g}", c.v_right_factor * (1 - c.alpha * c.alpha)),
      fmt::format("closure.chi=\"{}\"", c.chi)};
  Scene s = parse_scene("[system]\nLy = 25.0\n", "grid", o);
  {
    s.solver.tol = 1e-6;
    const SolveReport r = solve_steady(s);
    if (r.converged) {
      EXPECT_LE(r.error_estimate.max(), 1e-6);
      for (const auto* v :
           {&r.profiles.T, &r.profiles.n, &r.profiles.q, &r.profiles.zeta, &r.profiles.kappa_eff})
        for (double x : *v) ASSERT_TRUE(std::isfinite(x));
      EXPECT_TRUE(std::isfinite(r.pressure) && r.pressure > 0);
    } else {
      const bool named = r.error.find("close packing") != std::string::npos ||
                         r.error.find("kappa_eff") != std::string::npos ||
                         r.error.find("Newton stalled with |F| =") != std::string::npos ||
                         r.error.find("mesh limit") != std::string::npos ||
                         r.error.find("no steady state") != std::string::npos ||
                         r.error.find("admissible range") != std::string::npos;
      EXPECT_TRUE(named) << r.error;
      EXPECT_EQ(r.error.find("nan"), std::string::npos) << r.error;
      EXPECT_TRUE(r.profiles.T.empty());
      std::printf("  %s: %s\n", name(c).c_str(), r.error.c_str());
    }
  }
}
INSTANTIATE_TEST_SUITE_P(Grid, HardCases, ::testing::ValuesIn(grid()), [](const auto& info) {
  std::string n = name(info.param);
  for (char& ch : n)
    if (ch == '.' || ch == '-') ch = 'p';
  return n;
});
