// Learnt closures on data of known truth: stripes made by garzo-dufty times known bilinear
// corrections 1 + f(phi, alpha) (evaluated here by hand, not by the product's Legendre code), with
// jackknife noise at a run's size, are learnt back within the stated errors; a learnt closure with
// no correction solves bit for bit as its base; alpha outside the learnt range is refused and phi
// outside it levels off continuously.
#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "continuum/closure_registry.hpp"
#include "continuum/steady_solver.hpp"
#include "core/error.hpp"
#include "core/h5file.hpp"
#include "core/units.hpp"
#include "coupling/learn/learn.hpp"
#include "tests/coupling/synthetic_runs.hpp"

using namespace granflux;

namespace {

constexpr double kPhiLo = 0.1, kPhiHi = 0.55, kAlphaLo = 0.7, kAlphaHi = 0.99;

// The truth: f = c0 + c1 u + c2 v + c3 u v on u, v scaled to the ranges above.
struct Bilinear {
  double c[4];
  double operator()(double phi, double alpha) const {
    const double u = 2 * (phi - kPhiLo) / (kPhiHi - kPhiLo) - 1,
                 v = 2 * (alpha - kAlphaLo) / (kAlphaHi - kAlphaLo) - 1;
    return c[0] + c[1] * u + c[2] * v + c[3] * u * v;
  }
};
const Bilinear kPstar{{0.02, -0.015, 0.01, 0.005}}, kZeta{{0.05, -0.03, 0.0, 0.01}},
    kKappa{{-0.06, 0.04, 0.02, 0.0}}, kMu{{0.3, 0.0, -0.1, 0.0}};

// One run: n = n_w (1 + a s), T = T_w (1 - b s), s = sin(pi x / Lx), 40 stripes; q, zeta, p_xx by
// the corrected closure, q from the noiseless central differences (what the learner uses). Each
// field of each stripe gets G = 16 pseudo-values with relative scatter rel sqrt(G) (q: rel max|q|).
Observed synthetic_run(const Scene& s, double phi_w, double a, double b, double rel,
                       std::mt19937_64& rng) {
  const int K = 40, G = 16;
  ClosureParams p;
  p.alpha = s.alpha, p.spec.name = "garzo-dufty";
  const auto base = make_closure(p);
  Observed o;
  o.grid = StripeGrid(s.Lx, K, false);
  std::vector<double> T(K), n(K);
  for (int k = 0; k < K; ++k) {
    const double sn = std::sin(M_PI * o.grid.centre(k) / s.Lx);
    n[k] = number_density(phi_w) * (1 + a * sn), T[k] = 1e-3 * (1 - b * sn);
  }
  std::vector<double> truth[5];  // T, n, q, zeta, p_xx (kStripeFields order)
  for (int k = 0; k < K; ++k) {
    const double phi = area_fraction(n[k]);
    const Transport<double> t = base->transport(n[k], T[k]);
    const int kl = std::max(k - 1, 0), kr = std::min(k + 1, K - 1);
    const double h = o.grid.centre(kr) - o.grid.centre(kl);
    const double dT = (T[kr] - T[kl]) / h, dn = (n[kr] - n[kl]) / h;
    const double kappa = t.kappa() * (1 + kKappa(phi, s.alpha)),
                 mu = t.mu * (1 + kMu(phi, s.alpha));
    truth[0].push_back(T[k]), truth[1].push_back(n[k]);
    truth[2].push_back(-kappa * dT - mu * dn);
    truth[3].push_back(t.zeta * (1 + kZeta(phi, s.alpha)));
    truth[4].push_back(n[k] * T[k] * base->eos().pstar(phi) * (1 + kPstar(phi, s.alpha)));
  }
  double qmax = 0;
  for (double q : truth[2]) qmax = std::max(qmax, std::abs(q));
  std::normal_distribution<double> gauss;
  o.samples.groups = G;
  std::vector<double>* value[5] = {&o.T, &o.n, &o.q, &o.zeta, &o.p};
  std::vector<double>* error[5] = {&o.T_err, &o.n_err, &o.q_err, &o.zeta_err, &o.p_err};
  for (int f = 0; f < 5; ++f) {
    o.samples.field[f].assign(G, std::vector<double>(K));
    for (int k = 0; k < K; ++k) {
      const double sigma = f == 2 ? rel * qmax : rel * std::abs(truth[f][k]);
      double mean = 0;
      for (int g = 0; g < G; ++g) {
        const double y = truth[f][k] + std::sqrt(double(G)) * sigma * gauss(rng);
        o.samples.field[f][g][k] = y, mean += y / G;
      }
      value[f]->push_back(mean), error[f]->push_back(sigma);
    }
  }
  o.f.assign(K, 1.0);
  return o;
}

std::vector<LearnRun> synthetic_runs_set(double rel, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<LearnRun> runs;
  int i = 0;
  for (double alpha : {0.7, 0.8, 0.9, 0.99})
    for (const auto& [phi_w, a, b] : {std::tuple{0.12, 3.0, 0.6}, std::tuple{0.2, 1.5, 0.3}}) {
      const Scene s =
          synthetic_runs::fig2_scene(alpha, "[simulation]\nseed = " + std::to_string(++i));
      runs.push_back(learn_run(s, synthetic_run(s, phi_w, a, b, rel, rng), 1.0,
                               "synthetic_" + std::to_string(i)));
    }
  return runs;
}

}  // namespace

// Recovered within the stated errors: over 10 noise seeds the pulls (learnt - truth)/error at two
// points inside the data have a mean within 3 sigma of 0 and a spread within the 0.1 %-99.9 %
// range of a unit normal's sample s.d. (chi2 with 9 dof; 2 seeds in the sanitizer build); and the
// errors are small enough to see a 3 % error in p* and zeta, 15 % in kappa, 60 % in mu (the test's
// power). The pulls' mean and s.d. are printed: the estimator's bias and spread in units of its own
// error.
TEST(Learn, RecoversAKnownClosureWithinItsStatedErrors) {
  LearnOptions o;
  o.max_degree_phi = 3, o.max_degree_alpha = 1, o.mu = "learnt";
#ifdef __SANITIZE_ADDRESS__
  const int seeds = 2;  // the sanitizer build checks memory, not statistics: 30 times slower
#else
  const int seeds = 10;
#endif
  const std::pair<double, double> points[] = {{0.3, 0.85}, {0.45, 0.95}};
  const char* names[] = {"pstar", "zeta", "kappa", "mu"};
  const Bilinear* truths[] = {&kPstar, &kZeta, &kKappa, &kMu};
  // The test's power: a correction off by 3 of these would be seen (p*, zeta 3 %, kappa 15 %;
  // mu, which the heat flux pins only through n', 60 %).
  const double kMaxError[] = {0.01, 0.01, 0.05, 0.2};
  std::vector<double> z[4][2];
  double mean_err[4][2] = {};
  for (int seed = 1; seed <= seeds; ++seed) {
    const LearnResult res = learn_closure(synthetic_runs_set(2e-3, seed), o);
    const LearntModel& m = res.model;
    const LearntFunction* fns[] = {&m.pstar, &m.zeta, &m.kappa, &m.mu};
    for (int f = 0; f < 4; ++f) {
      ASSERT_GE(fns[f]->degree_phi, 0) << names[f] << ": no correction learnt";
      for (int p = 0; p < 2; ++p) {
        const auto [phi, alpha] = points[p];
        double err = 0;
        const double v = m.value(*fns[f], phi, alpha, &err);
        ASSERT_GT(err, 0) << names[f];
        EXPECT_LT(err, kMaxError[f]) << names[f] << " at phi " << phi << ": too weak";
        mean_err[f][p] += err / seeds;
        z[f][p].push_back((v - (*truths[f])(phi, alpha)) / err);
      }
    }
    for (const LearntReport& r : res.reports) {
      // chi2/dof of a correct model with a 16-group covariance: 1 plus a few 10 % from the
      // estimated covariance; 5 sigma of chi2 at 190 dof is 0.5.
      EXPECT_GT(r.chi2_dof(), 0.5) << r.name;
      EXPECT_LT(r.chi2_dof(), 1.8) << r.name;
    }
  }
  for (int f = 0; f < 4; ++f)
    for (int p = 0; p < 2; ++p) {
      double mean = 0, var = 0;
      for (double v : z[f][p]) mean += v / seeds;
      for (double v : z[f][p]) var += (v - mean) * (v - mean) / (seeds - 1);
      std::printf(
          "%s at phi %.2f, alpha %.2f: pull mean %+.2f, s.d. %.2f over %d seeds; error %.4f\n",
          names[f], points[p].first, points[p].second, mean, std::sqrt(var), seeds, mean_err[f][p]);
      const double dof = seeds - 1;
      EXPECT_LT(std::abs(mean), 3.0 / std::sqrt(double(seeds))) << names[f];
      EXPECT_GT(std::sqrt(var), std::sqrt(gsl_cdf_chisq_Pinv(0.001, dof) / dof)) << names[f];
      EXPECT_LT(std::sqrt(var), std::sqrt(gsl_cdf_chisq_Pinv(0.999, dof) / dof)) << names[f];
    }
}

// With no correction the learnt closure is its base: same profiles, bit for bit.
TEST(Learn, WithoutCorrectionsSolvesAsItsBaseBitForBit) {
  LearntModel m;
  m.base = "garzo-dufty", m.phi_lo = kPhiLo, m.phi_hi = kPhiHi, m.alpha_lo = 0.8, m.alpha_hi = 0.95;
  m.mu_from = "base";
  const std::string path = ::testing::TempDir() + "granflux_learnt_zero.h5";
  {
    H5File f(path, H5File::Mode::Create);
    m.write(f);
    f.commit();
  }
  const SolveReport a =
      solve_steady(synthetic_runs::fig2_scene(0.9, "[closure]\nname = \"garzo-dufty\""));
  const SolveReport b =
      solve_steady(synthetic_runs::fig2_scene(0.9, "[closure]\nname = \"learnt:" + path + "\""));
  ASSERT_TRUE(a.converged && b.converged) << a.error << b.error;
  EXPECT_EQ(a.pressure, b.pressure);
  EXPECT_EQ(a.profiles.T, b.profiles.T);
  EXPECT_EQ(a.profiles.n, b.profiles.n);
  EXPECT_EQ(a.profiles.q, b.profiles.q);
}

TEST(Learn, AlphaOutsideTheLearntRangeIsRefused) {
  LearntModel m;
  m.phi_lo = kPhiLo, m.phi_hi = kPhiHi, m.alpha_lo = 0.8, m.alpha_hi = 0.95;
  const std::string path = ::testing::TempDir() + "granflux_learnt_range.h5";
  {
    H5File f(path, H5File::Mode::Create);
    m.write(f);
    f.commit();
  }
  for (double alpha : {0.7, 0.99}) {
    try {
      make_closure(synthetic_runs::fig2_scene(alpha, "[closure]\nname = \"learnt:" + path + "\""));
      ADD_FAILURE() << "alpha " << alpha << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("outside the range [0.8, 0.95]"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(
      make_closure(synthetic_runs::fig2_scene(0.9, "[closure]\nname = \"learnt:" + path + "\"")));
  ClosureSpec spec;
  spec.name = "learnt:" + path;
  EXPECT_EQ(largest_alpha(spec), 0.95);
}

// Past the learnt phi range a correction continues with its edge value and slope (once
// differentiable) and levels off within |f'(e)| w of its edge value.
TEST(Learn, PhiOutsideTheLearntRangeLevelsOffContinuously) {
  PhiCorrection f;
  f.lo = 0.2, f.hi = 0.5, f.c = {0.1, 0.05, -0.02};
  const double eps = 1e-7;
  for (double edge : {f.lo, f.hi}) {
    const double in = edge == f.lo ? edge + eps : edge - eps,
                 out = edge == f.lo ? edge - eps : edge + eps;
    EXPECT_NEAR(f.eval(in), f.eval(out), 1e-6);
    EXPECT_NEAR(f.eval(in, true), f.eval(out, true), 1e-4);
    // Finite-difference slope outside matches the stated derivative.
    const double x = edge == f.lo ? edge - 0.02 : edge + 0.02, h = 1e-6;
    EXPECT_NEAR((f.eval(x + h) - f.eval(x - h)) / (2 * h), f.eval(x, true), 1e-6);
    const double far = edge == f.lo ? -1.0 : 2.0, slope = f.eval(in, true) * (f.hi - f.lo) / 2;
    EXPECT_LE(std::abs(f.eval(far) - f.eval(in)),
              std::abs(slope) * PhiCorrection::kEdgeWidth * (1 + 1e-4));
  }
}

TEST(Learn, RunsTooAnisotropicEverywhereAreSkippedAndNamed) {
  std::mt19937_64 rng(3);
  std::vector<LearnRun> runs = synthetic_runs_set(2e-3, 11);
  const Scene s = synthetic_runs::fig2_scene(0.9, "[simulation]\nseed = 99");
  Observed o = synthetic_run(s, 0.15, 2.0, 0.5, 2e-3, rng);
  o.anisotropy.assign(o.T.size(), 0.5);
  runs.push_back(learn_run(s, o, 1.0, "anisotropic", 0.2));
  EXPECT_TRUE(runs.back().mean.empty());
  LearnOptions opt;
  opt.max_degree_phi = 1, opt.max_degree_alpha = 1;
  const LearnResult res = learn_closure(runs, opt);
  ASSERT_EQ(res.skipped.size(), 1u);
  EXPECT_NE(res.skipped[0].find("anisotropic: 0 of"), std::string::npos) << res.skipped[0];
  EXPECT_EQ(res.model.run_paths.size(), runs.size() - 1);
}
