// The two BVP methods against each other, against an analytic solution, and their error estimates
// against much finer solves; conservation and symmetry of the solution.
#include <gtest/gtest.h>

#include <cmath>

#include "continuum/pair_correlation.hpp"
#include "continuum/steady_solution.hpp"
#include "core/error.hpp"

using namespace granflux;

namespace {
Scene fig2(const std::vector<std::string>& o = {}) {
  return parse_scene(R"(
[system]
N = 256
Lx = 20.0
Ly = 25.0
alpha = 0.9
)",
                     "fig2", o);
}
SteadySolution solve(Scene s, const std::string& method, double tol) {
  s.solver.method = parse_choice<SolverMethod>(method, "method");
  s.solver.tol = tol;
  return SteadySolution::solve(s);
}
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
}  // namespace

// Paper scenes: Fig. 2 and the alpha range of Figs. 3/5, plus a long box of Fig. 4.
class MethodsAgree : public ::testing::TestWithParam<std::vector<std::string>> {};
TEST_P(MethodsAgree, GlobalAndShootingWithin1e7) {
  Scene s = fig2(GetParam());
  const SteadySolution g = solve(s, "global", 1e-10), m = solve(s, "shooting", 1e-10);
  ASSERT_TRUE(g.converged()) << g.cause();
  ASSERT_TRUE(m.converged()) << m.cause();
  EXPECT_LT(rel(m.pressure(), g.pressure()), 1e-7);
  const Diagnostics &dg = g.diagnostics(), &dm = m.diagnostics();
  EXPECT_LT(rel(dm.T_center, dg.T_center), 1e-7);
  EXPECT_LT(rel(dm.T_wall_left, dg.T_wall_left), 1e-7);
  EXPECT_LT(rel(dm.n_center, dg.n_center), 1e-7);
  EXPECT_LT(rel(dm.T0_mean, dg.T0_mean), 1e-7);
}
INSTANTIATE_TEST_SUITE_P(
    PaperScenes, MethodsAgree,
    ::testing::Values(std::vector<std::string>{}, std::vector<std::string>{"system.alpha=0.99"},
                      std::vector<std::string>{"system.alpha=0.8"},
                      std::vector<std::string>{"closure.name=\"garzo-dufty\""},
                      std::vector<std::string>{"system.Lx=80.4", "system.alpha=0.99"}));

// Constant kappa, no mu, no loss, fixed wall temperatures: T is linear and q = -kappa dT/dx.
TEST(Solver, LinearProfileOfPureConduction) {
  Scene s = fig2({"closure.name=\"constant\"", "closure.kappa=0.7", "closure.mu_value=0.0",
                  "closure.zeta=false", "boundary.family=\"temperature\"", "boundary.T_left=0.02",
                  "boundary.T_right=0.005"});
  for (const char* method : {"global", "shooting"}) {
    const SolveReport r = solve(s, method, 1e-10).report();
    ASSERT_TRUE(r.converged) << r.error;
    const auto& p = r.profiles;
    const double L = p.x.back() - p.x.front(), slope = (0.005 - 0.02) / L;
    for (size_t i = 0; i < p.x.size(); ++i) {
      EXPECT_NEAR(p.T[i], 0.02 + slope * (p.x[i] - p.x.front()), 1e-9 * 0.02) << method;
      EXPECT_NEAR(p.q[i], -0.7 * slope, 1e-9 * 0.7 * std::abs(slope)) << method;
    }
  }
}

// The reported error estimate must bound the true error (measured against a solve 1000x tighter
// than the tightest checked, whose own error, below 1e-10, is the additive slack).
TEST(Solver, ErrorEstimateIsHonest) {
  for (const char* method : {"global", "shooting"})
    for (const auto& o :
         {std::vector<std::string>{}, std::vector<std::string>{"system.alpha=0.7"},
          std::vector<std::string>{"system.alpha=0.6", "closure.chi=\"divergent\""}}) {
      Scene s = fig2(o);
      const SteadySolution ref = solve(s, "global", 1e-10);
      ASSERT_TRUE(ref.converged()) << ref.cause();
      for (double tol : {1e-5, 1e-7}) {
        const SteadySolution sol = solve(s, method, tol);
        const SolveReport& r = sol.report();
        ASSERT_TRUE(r.converged) << r.error;
        EXPECT_LE(r.error_estimate.max(), tol);
        const double errP = rel(r.pressure, ref.pressure());
        const double errT = rel(sol.diagnostics().T_center, ref.diagnostics().T_center);
        EXPECT_LE(errP, r.error_estimate.P + 1e-10) << method << " tol " << tol;
        EXPECT_LE(errT, r.error_estimate.T + 1e-10) << method << " tol " << tol;
        EXPECT_LE(std::max(errP, errT), tol) << method;
      }
    }
}

// Exact identity of docs/design.md §2: (v_L + v_R)/2 P = -integral zeta dx, and q antisymmetric.
TEST(Solver, GlobalEnergyBalanceAndSymmetry) {
  Scene s = fig2();
  const SteadySolution sol = solve(s, "global", 1e-10);
  const SolveReport& r = sol.report();
  ASSERT_TRUE(r.converged);
  const Diagnostics& d = sol.diagnostics();
  // Both sides carry the solution's error (estimate e, relative): the bound is a few e.
  const double e = r.error_estimate.max();
  EXPECT_NEAR(0.5 * (s.v_left() + s.v_right()) * r.pressure, -d.integral_zeta,
              4 * e * std::abs(d.integral_zeta));
  EXPECT_LT(std::abs(d.conservation_residual), 4 * e);
  // Symmetric driving: T(x) = T(-x) and q(x) = -q(-x) within the solution's error, compared on the
  // solution's own interpolant at mirrored points (the adapted mesh need not be symmetric).
  const double qscale = std::abs(r.profiles.q.front());
  for (double x : {0.05, 0.2, 0.37, 0.5}) {
    const LocalFields a = sol.at(-x * s.Lx), b = sol.at(x * s.Lx);
    EXPECT_NEAR(a.T, b.T, 2 * r.error_estimate.T * a.T) << x;
    EXPECT_NEAR(a.q, -b.q, 2 * r.error_estimate.q * qscale) << x;
  }
  EXPECT_NEAR(r.profiles.q.front(), 0.5 * s.v_left() * r.pressure, 1e-10 * qscale);
}

TEST(Solver, ImpossibleScenesSayWhy) {
  SolveReport r =
      solve(fig2({"system.alpha=1.0", "walls.left.v_drive=0.1"}), "global", 1e-8).report();
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.error.find("no steady state"), std::string::npos) << r.error;
  r = solve(fig2({"walls.left.kind=\"elastic\"", "walls.right.kind=\"elastic\""}), "global", 1e-8)
          .report();
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.error.find("cools to T = 0"), std::string::npos) << r.error;
  r = solve(fig2({"system.alpha=0.6"}), "global", 1e-8).report();
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.error.find("close packing"), std::string::npos) << r.error;
  r = solve(fig2({"closure.kappa_kinetic=false", "closure.kappa_collisional=false"}), "global",
            1e-8)
          .report();
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.error.find("kappa_eff"), std::string::npos) << r.error;
}

TEST(Solver, AsymmetricDrivingPutsTheHotSideLeft) {
  const SolveReport r = solve(fig2({"walls.right.v_drive=0.05"}), "global", 1e-8).report();
  ASSERT_TRUE(r.converged) << r.error;
  EXPECT_GT(r.profiles.T.front(), r.profiles.T.back());
  EXPECT_NEAR(r.profiles.q.back(), -0.5 * 0.05 * r.pressure, 1e-8 * r.pressure);
}

// The solution read anywhere: at the mesh nodes the interpolant gives the nodal profiles, the
// number of disks per length integrates to lambda = N/Ly (the m(x_R) = lambda condition), and an
// unsolved scene refuses to be read with its cause.
TEST(SteadySolution, EvaluatesAndIntegratesTheSolvedProfile) {
  const Scene s = fig2();
  const SteadySolution sol = solve(s, "global", 1e-10);
  ASSERT_TRUE(sol.converged()) << sol.cause();
  const Profiles& p = sol.profiles();
  for (size_t i = 0; i < p.x.size(); i += 7) {
    const LocalFields f = sol.at(p.x[i]);
    EXPECT_NEAR(f.T, p.T[i], 1e-12 * p.T[i]);
    EXPECT_NEAR(f.n, p.n[i], 1e-12 * p.n[i]);
    EXPECT_NEAR(f.q, p.q[i], 1e-12 * std::abs(p.q.front()));
    EXPECT_NEAR(f.kappa, p.kappa[i], 1e-12 * p.kappa[i]);
    EXPECT_DOUBLE_EQ(f.P, sol.pressure());
  }
  const FieldIntegrals all = sol.integrate(-s.Lx, s.Lx);  // clamped to the centres' range
  EXPECT_NEAR(all.length, s.Lx - 1.0, 1e-12);
  EXPECT_NEAR(all.n, s.line_density(), 4 * sol.report().error_estimate.max() * s.line_density());
  EXPECT_NEAR(all.zeta, sol.diagnostics().integral_zeta, 1e-8 * std::abs(all.zeta));
  const SteadySolution bad = solve(fig2({"system.alpha=0.6"}), "global", 1e-8);
  ASSERT_FALSE(bad.converged());
  try {
    bad.at(0.0);
    FAIL() << "an unsolved scene was read";
  } catch (const ComputeError& e) {
    EXPECT_NE(std::string(e.what()).find("close packing"), std::string::npos) << e.what();
  }
}

// knudsen-layer: each wall layer holds c/(2 sqrt2 chi(phi_wall)) disks per unit length outside the
// continuum profile. Second method: exact-flux with those disks taken out of N must give the same
// profile (the wall densities read from the first solve), and the profile must integrate to what
// remains.
TEST(Solver, KnudsenLayerHoldsItsDisksOutsideTheProfile) {
  const double c = 0.8;
  const Scene s =
      fig2({"boundary.family=\"knudsen-layer\"", "boundary.layer_left=0.8",
            "boundary.layer_right=0.8", "boundary.eta_left=1.01", "boundary.eta_right=1.01"});
  const SteadySolution k = solve(s, "global", 1e-10);
  ASSERT_TRUE(k.converged()) << k.cause();
  auto held = [&](double x) {  // disks per unit length in the layer at the wall next to x
    const double phi = k.at(x).phi;
    return c / (2 * std::sqrt(2.0) * henderson_chi(phi));
  };
  const double left = held(s.x_left()), right = held(s.x_right());
  const double e = 4 * k.report().error_estimate.max();
  const FieldIntegrals all = k.integrate(s.x_left(), s.x_right());
  EXPECT_NEAR(all.n, s.line_density() - left - right, e * s.line_density());
  Scene fewer = fig2(
      {"boundary.family=\"flux-efficiency\"", "boundary.eta_left=1.01", "boundary.eta_right=1.01"});
  fewer.N = 1;  // N is an integer; the continuum problem only sees N/Ly, so set the line density
                // through Ly
  fewer.Ly = 1.0 / (s.line_density() - left - right);
  const SteadySolution f = solve(fewer, "global", 1e-10);
  ASSERT_TRUE(f.converged()) << f.cause();
  EXPECT_NEAR(f.pressure(), k.pressure(), e * k.pressure());
  for (double x : {-9.0, -5.0, 0.0, 3.0, 9.4}) {
    EXPECT_NEAR(f.at(x).T, k.at(x).T, e * k.at(x).T) << x;
    EXPECT_NEAR(f.at(x).n, k.at(x).n, e * k.at(x).n) << x;
  }
}
