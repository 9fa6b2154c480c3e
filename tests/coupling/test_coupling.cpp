// Coupling on synthetic runs with known answers: continuum profiles with known kappa, mu and wall
// parameters plus Gaussian noise of known size must be recovered within their reported errors, with
// chi^2/dof as the chi^2 distribution allows; the designed drive must obey the exact v^2 scaling.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "continuum/closure_registry.hpp"
#include "continuum/energy_balance.hpp"
#include "core/error.hpp"
#include "core/scene_edit.hpp"
#include "coupling/compare/closure_ranking.hpp"
#include "coupling/compare/compare.hpp"
#include "coupling/compare/local_flux.hpp"
#include "coupling/compare/transport_fit.hpp"
#include "coupling/walls/bc_families.hpp"
#include "coupling/walls/bc_optimise.hpp"
#include "coupling/walls/drive_design.hpp"
#include "tests/coupling/synthetic_runs.hpp"

using namespace granflux;

namespace {
Scene fig2_scene(const std::string& extra = "") { return synthetic_runs::fig2_scene(0.9, extra); }
// 99.9 % bounds of chi^2/dof for `dof` degrees of freedom (Wilson-Hilferty).
bool chi2_plausible(double chi2_dof, int dof) {
  const double s = std::sqrt(2.0 / (9.0 * dof)), z = 3.29;
  const double lo = std::pow(1 - 2.0 / (9 * dof) - z * s, 3),
               hi = std::pow(1 - 2.0 / (9 * dof) + z * s, 3);
  return chi2_dof > lo && chi2_dof < hi;
}
// Measured-like data from the theory's stripe averages, with relative noise rel (q: relative to max
// |q|).
Observed noisy(const TheoryStripes& t, const StripeGrid& g, const Scene& s, double rel,
               unsigned seed) {
  std::mt19937_64 rng(seed);
  return synthetic_runs::noisy_stripes(t, g, s, rel, rel, &rng);
}
}  // namespace

// q = -kappa T' - mu n' holds pointwise for the constant closure: sample the solution at stripe
// centres.
TEST(TransportFit, RecoversKnownCoefficientsFromNoisyProfiles) {
  const double K = 0.12, M = -0.002;
  const Scene s = fig2_scene(R"(
[closure]
name = "constant"
kappa = 0.12
mu_value = -0.002
base = "jenkins-richman"
)");
  const SteadySolution sol = SteadySolution::solve(s);
  ASSERT_TRUE(sol.converged()) << sol.cause();
  const StripeGrid g(s.Lx, 40, false);
  std::vector<double> x;
  for (int k = 0; k < g.size(); ++k) x.push_back(g.centre(k));
  TheoryStripes t;
  for (const LocalFields& f : sol.at(x)) t.T.push_back(f.T), t.n.push_back(f.n), t.q.push_back(f.q);
  int pulls = 0;
  double chi2 = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Observed o = noisy(t, g, s, 0.002, seed);
    const TransportFit f = fit_transport(gradients(o), "whole", s.Lx);
    const double zk = (f.kappa - K) / f.kappa_err, zm = (f.mu - M) / f.mu_err;
    std::printf(
        "seed %u: kappa %.5f ± %.5f (z %.2f), mu %.6f ± %.6f (z %.2f), chi2/dof %.2f, corr %.3f\n",
        seed, f.kappa, f.kappa_err, zk, f.mu, f.mu_err, zm, f.chi2_dof, f.correlation);
    EXPECT_LT(std::abs(zk), 4.0);
    EXPECT_LT(std::abs(zm), 4.0);
    chi2 += zk * zk;
    ++pulls;
    EXPECT_TRUE(chi2_plausible(f.chi2_dof, f.points - 2)) << f.chi2_dof;
  }
  // The pulls of kappa over ten seeds are chi^2 with 10 dof: 99.9 % bounds 1.48 to 29.6.
  EXPECT_GT(chi2, 1.48);
  EXPECT_LT(chi2, 29.6);
}

// The error bar of a ranking: for one run the noncentral chi^2's spread, checked against 4000
// replicas of 60 Gaussian residuals around fixed offsets (chi^2/dof about 5); the replicas'
// standard deviation has a relative error of 1/sqrt(2 * 4000) = 1.1 %, so 5 % is 4.5 of them. For
// several runs, the standard error of their mean.
TEST(ClosureRanking, ChiSquareErrorBars) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss;
  const int nu = 60, replicas = 4000;
  std::vector<double> offset(nu);
  for (int i = 0; i < nu; ++i) offset[i] = 2.0 * std::sin(0.3 * i);
  double s1 = 0, s2 = 0;
  for (int r = 0; r < replicas; ++r) {
    double chi2 = 0;
    for (int i = 0; i < nu; ++i) chi2 += std::pow(offset[i] + gauss(rng), 2);
    s1 += chi2 / nu, s2 += std::pow(chi2 / nu, 2);
  }
  const double mean = s1 / replicas, sd = std::sqrt(s2 / replicas - mean * mean);
  EXPECT_NEAR(chi2_dof_error({mean}, nu), sd, 0.05 * sd) << mean;
  EXPECT_NEAR(chi2_dof_error({1.0, 3.0}, nu), 1.0, 1e-12);  // sd sqrt(2), over sqrt(2) runs
}

TEST(BcOptimise, RecoversFluxEfficiencyAndWallTemperature) {
  for (const BoundaryFamily family :
       {BoundaryFamily::FluxEfficiency, BoundaryFamily::Temperature}) {
    const std::string bc =
        family == BoundaryFamily::FluxEfficiency
            ? "[boundary]\nfamily = \"flux-efficiency\"\neta_left = 0.8\neta_right = 0.8\n"
            : "[boundary]\nfamily = \"temperature\"\nT_left = 0.02\nT_right = 0.02\n";
    const double truth = family == BoundaryFamily::FluxEfficiency ? 0.8 : 0.02;
    const Scene s = fig2_scene(bc);
    const StripeGrid g(s.Lx, 20, false);
    const TheoryStripes t = theory_on_stripes(s, g);
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const Observed o = noisy(t, g, s, 0.003, seed);
      const BcFit f = optimise_bc(fig2_scene(), o, family, 0.8);
      const double z = (f.values[0] - truth) / f.errors[0];
      std::printf("%s seed %u: %.6f ± %.6f (z %.2f), chi2/dof %.2f, %d solves, %.3f s\n",
                  to_string(family), seed, f.values[0], f.errors[0], z, f.chi2_dof, f.solves,
                  f.seconds);
      EXPECT_LT(std::abs(z), 4.0);
      EXPECT_TRUE(chi2_plausible(f.chi2_dof, f.points - 1)) << f.chi2_dof;
    }
  }
}

// Both knudsen-layer parameters from synthetic data made with known ones: eta moves the energy the
// wall delivers, the layer the disks left to the profile, so the two are separately identified.
TEST(BcOptimise, RecoversTheKnudsenLayer) {
  const Scene s = fig2_scene(
      "[boundary]\nfamily = \"knudsen-layer\"\neta_left = 1.01\neta_right = 1.01\nlayer_left = "
      "0.6\nlayer_right = 0.6\n");
  const StripeGrid g(s.Lx, 20, false);
  const TheoryStripes t = theory_on_stripes(s, g);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Observed o = noisy(t, g, s, 0.003, seed);
    const BcFit f = optimise_bc(fig2_scene(), o, BoundaryFamily::KnudsenLayer, 0.8);
    ASSERT_EQ(f.names, (std::vector<std::string>{"eta", "layer"}));
    const double ze = (f.values[0] - 1.01) / f.errors[0], zl = (f.values[1] - 0.6) / f.errors[1];
    std::printf(
        "knudsen-layer seed %u: eta %.5f ± %.5f (z %.2f), layer %.4f ± %.4f (z %.2f), chi2/dof "
        "%.2f\n",
        seed, f.values[0], f.errors[0], ze, f.values[1], f.errors[1], zl, f.chi2_dof);
    EXPECT_LT(std::abs(ze), 4.0);
    EXPECT_LT(std::abs(zl), 4.0);
    EXPECT_TRUE(chi2_plausible(f.chi2_dof, f.points - 2)) << f.chi2_dof;
  }
  // Side by side, the family the data were made with must be the best by chi^2 + 2k.
  const FamilyComparison c =
      compare_families(fig2_scene(), noisy(t, g, s, 0.003, 1), 0.8, false, 2.0);
  EXPECT_EQ(c.best, "knudsen-layer");
  EXPECT_EQ(c.families.size(), fitted_families().size() + 1);
}

TEST(BcOptimise, RejectsAFamilyTheDataCannotIdentify) {
  const Scene s = fig2_scene();
  const StripeGrid g(s.Lx, 20, false);
  const Observed o = noisy(theory_on_stripes(s, g), g, s, 0.003, 1);
  EXPECT_THROW(optimise_bc(s, o, BoundaryFamily::FluxEfficiency, 0.01),
               InputError);                                                     // no bulk stripes
  EXPECT_THROW(optimise_bc(s, o, BoundaryFamily::ExactFlux, 0.8), InputError);  // nothing to fit
}

TEST(Compare, TheoryAgainstItselfGivesChiSquareOne) {
  const Scene s = fig2_scene();
  const StripeGrid g(s.Lx, 20, false);
  const TheoryStripes t = theory_on_stripes(s, g);
  // Noise-free data with 1 % error bars: compare must evaluate the theory exactly as it was
  // averaged.
  Observed exact = noisy(t, g, s, 0.01, 1);
  exact.T = t.T, exact.n = t.n, exact.q = t.q;
  EXPECT_LT(compare_run(s, exact, 2.0).chi2_dof_all, 1e-12);
  Observed o = noisy(t, g, s, 0.01, 2);
  const Comparison c = compare_run(s, o, 2.0);
  EXPECT_TRUE(chi2_plausible(c.chi2_dof_all, 3 * 20)) << c.chi2_dof_all;
  // Pure noise spreads chi^2 evenly: the 12 of 60 values outside the bulk hold a share distributed
  // as Beta(6, 24), mean 0.2 and standard deviation 0.072; 0.15 is two of them (the seed is fixed).
  EXPECT_NEAR(c.wall_layer_share, 0.2, 0.15);
  EXPECT_NEAR(c.P_theory, t.P, 1e-12 * t.P);
}

// The measured family on data made from a solved profile: the run's T at the inner points and the
// disks between them reproduce that profile inside, so chi^2 vanishes and the pressure is
// predicted, not imposed.
TEST(Compare, MeasuredFamilyReproducesTheProfileItWasTakenFrom) {
  const Scene s = fig2_scene();
  const StripeGrid g(s.Lx, 40, false);
  const TheoryStripes t = theory_on_stripes(s, g);
  Observed exact = noisy(t, g, s, 1e-3, 1);
  exact.T = t.T, exact.n = t.n, exact.q = t.q;
  for (const char* inner : {"5.0", "2.5"}) {
    const Scene m = with_overrides(
        s, {"boundary.family=\"measured\"", fmt::format("boundary.x_left=-{}", inner),
            fmt::format("boundary.x_right={}", inner)});
    const Comparison c = compare_run(m, exact, 2.0);
    ASSERT_TRUE(c.measured_family);
    EXPECT_NEAR(c.imposed.x_right, std::stod(inner), 1e-12);
    EXPECT_EQ(c.fields[0].points_all, static_cast<int>(std::lround(4 * std::stod(inner))));
    // What remains is the 4th-order error of the point values of T at the ends.
    EXPECT_LT(c.chi2_dof_all, 2e-3) << inner;
    EXPECT_NEAR(c.P_theory / t.P, 1.0, 1e-4) << inner;
    // The imposed values' errors reach the theory: errors of 1e-3 on T at the ends move P by ~1e-3.
    EXPECT_GT(c.P_theory_err, 1e-4 * t.P);
    EXPECT_LT(c.P_theory_err, 1e-2 * t.P);
  }
  // Points that leave no room for the four stripes of the reconstruction are refused.
  EXPECT_THROW(
      compare_run(with_overrides(s, {"boundary.family=\"measured\"", "boundary.x_left=-9.4"}),
                  exact, 2.0),
      InputError);
  // A solve of the measured family without its values says which are missing.
  EXPECT_THROW(SteadySolution::solve(with_overrides(s, {"boundary.family=\"measured\""})),
               InputError);
}

// The paper's local test on data made from a solved profile of a known closure: that closure
// predicts the measured flux from the measured fields (up to the O(dx^2) of central differences of
// stripe averages), and one with twice its kappa fails.
TEST(LocalFlux, TheClosureOfTheDataPredictsItsFlux) {
  const Scene s = fig2_scene("[closure]\nname = \"constant\"\nkappa = 0.15\nmu_value = -0.002\n");
  const StripeGrid g(s.Lx, 40, false);
  Observed exact = noisy(theory_on_stripes(s, g), g, s, 1e-3, 1);
  const TheoryStripes t = theory_on_stripes(s, g);
  exact.T = t.T, exact.n = t.n, exact.q = t.q;
  const LocalFluxTest same = local_flux_test(s, exact);
  for (const auto& r : same.regions) {
    EXPECT_GT(r.points, 5) << r.region;
    EXPECT_NEAR(r.ratio, 1.0, 0.01) << r.region;
  }
  const LocalFluxTest twice = local_flux_test(with_overrides(s, {"closure.kappa=0.3"}), exact);
  // Doubling kappa doubles the -kappa dT/dx part only; the -mu dn/dx part (mu < 0 here) stays.
  EXPECT_GT(twice.regions[0].ratio, 1.2);
  EXPECT_LT(twice.regions[0].ratio, 2.0);
  EXPECT_GT(twice.regions[0].chi2_dof, 100.0);
}

// The exact-flux problem is homogeneous: T -> s^2 T, q -> s^3 q under v -> s v, so T0 and P scale
// as v^2.
TEST(DriveDesign, FollowsTheExactVSquaredScaling) {
  const Scene s = fig2_scene();
  const SteadySolution sol = SteadySolution::solve(s);
  ASSERT_TRUE(sol.converged());
  const double v0 = s.v_left(), T0 = sol.mean_temperature();
  const DriveDesign d = design_drive(s, "T0", 3.0 * T0);
  EXPECT_NEAR(d.v_drive, v0 * std::sqrt(3.0), 1e-7 * v0);
  const DriveDesign p = design_drive(s, "P", 0.5 * sol.pressure());
  EXPECT_NEAR(p.v_drive, v0 * std::sqrt(0.5), 1e-7 * v0);
  EXPECT_THROW(design_drive(s, "T", 1.0), InputError);
  EXPECT_THROW(design_drive(s, "T0", -1.0), InputError);
}
