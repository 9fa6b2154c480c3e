// What the transport fit can identify, on a closure's own solution averaged over stripes plus
// Gaussian noise of known sigma: the reported bias is the estimator's mean offset over noise
// replicas, the amplitude fit q = -A kappa_cl T' - B mu_cl n' recovers the known A, B with pulls of
// mean 0 and variance 1, and kappa_eff = -q/T' on noise-free data is kappa_cl + mu_cl n'/T' up to a
// discretisation error ~ h^2.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "continuum/closure_registry.hpp"
#include "coupling/compare/theory_stripes.hpp"
#include "coupling/compare/transport_fit.hpp"
#include "tests/coupling/synthetic_runs.hpp"

using namespace granflux;

namespace {
Scene fig2_scene(double alpha, const std::string& extra = "") {
  return synthetic_runs::fig2_scene(alpha, extra);
}
// Relative noise: sigma_T = rel T, sigma_n = rel n, sigma_q = rel_q max|q|, independent per stripe.
struct Noise {
  double rel = 0.003, rel_q = 0.01;
};
// Stripe averages of the theory with the error bars of `noise`; values noisy when rng is given.
Observed synthetic(const TheoryStripes& t, const StripeGrid& g, const Scene& s, Noise noise,
                   std::mt19937_64* rng) {
  return synthetic_runs::noisy_stripes(t, g, s, noise.rel, noise.rel_q, rng);
}
struct Stats {
  double mean = 0, var = 0, sem = 0;  // mean, sample variance, standard error of the mean
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x / v.size();
  for (double x : v) s.var += (x - s.mean) * (x - s.mean) / (v.size() - 1.0);
  s.sem = std::sqrt(s.var / v.size());
  return s;
}
ClosurePoints closure_values(const Scene& s, const Observed& o, const GradientData& g) {
  return closure_at_points(*make_closure(s), o, g);
}
}  // namespace

// (a) The bias reported from the noise-free profile is the mean over 200 noise replicas of the
// fitted value minus the closure's mean over the region (evaluated here, independently of the
// library's average), within 3.5 standard errors of the replicas' mean (6 comparisons).
TEST(FitIdentifiability, BiasIsTheMeanOffsetOverNoiseReplicas) {
  const Scene s = fig2_scene(0.9);
  const StripeGrid g(s.Lx, 20, false);
  const TheoryStripes t = theory_on_stripes(s, g);
  const Observed exact = synthetic(t, g, s, Noise{}, nullptr);
  std::string warning;
  const std::vector<ClosureCheck> checks = closure_checks(s, exact, warning);
  ASSERT_TRUE(warning.empty()) << warning;
  const GradientData ge = gradients(exact);
  const auto closure = make_closure(s);
  std::mt19937_64 rng(29);
  const int replicas = 200;
  for (const ClosureCheck& c : checks) {
    ASSERT_TRUE(c.solved);
    double kc = 0, mc = 0;
    int points = 0;
    for (size_t i = 0; i < ge.x.size(); ++i) {
      const bool inner = std::abs(ge.x[i]) < s.Lx / 4;
      if (c.region != "whole" && inner != (c.region == "inner")) continue;
      const int k = ge.stripe[i];
      const auto tr = closure->transport(t.n[k], t.T[k]);
      kc += tr.kappa(), mc += tr.mu, ++points;
    }
    kc /= points, mc /= points;
    EXPECT_NEAR(c.kappa_closure, kc, 1e-12 * kc);
    std::vector<double> kf, mf;
    for (int r = 0; r < replicas; ++r) {
      const TransportFit f =
          fit_transport(gradients(synthetic(t, g, s, Noise{}, &rng)), c.region, s.Lx, false);
      kf.push_back(f.kappa), mf.push_back(f.mu);
    }
    const Stats sk = stats(kf), sm = stats(mf);
    EXPECT_NEAR(sk.mean - kc, c.kappa_bias(), 3.5 * sk.sem) << c.region;
    EXPECT_NEAR(sm.mean - mc, c.mu_bias(), 3.5 * sm.sem) << c.region;
    // The bias is real: larger than the replicas' scatter of the mean at this noise.
    EXPECT_GT(std::abs(c.kappa_bias()), 3.5 * sk.sem) << c.region;
    RecordProperty(c.region + "_kappa_bias_relative", fmt::format("{:.4f}", c.kappa_bias() / kc));
  }
}

// (b) A = B = 1 on the closure's own noisy profile, and A = 1.2, B = 1 when the data come with
// kappa scaled by 1.2, each within the reported discretisation bias (scaled with the truth) + 3
// standard errors.
TEST(FitIdentifiability, AmplitudesRecoverTheClosureAndAScaledKappa) {
  const Scene s = fig2_scene(0.9);
  const StripeGrid g(s.Lx, 20, false);
  for (const double scale : {1.0, 1.2}) {
    const Scene data = fig2_scene(0.9, fmt::format("[closure]\nkappa_scale = {}\n", scale));
    const TheoryStripes t = theory_on_stripes(data, g);
    std::mt19937_64 rng(7);
    const Observed o = synthetic(t, g, s, Noise{}, &rng);
    std::string warning;
    // The bias of the amplitude fit on the data's own closure: A/scale - 1 and B - 1 there.
    const std::vector<ClosureCheck> own =
        closure_checks(data, synthetic(t, g, s, Noise{}, nullptr), warning);
    ASSERT_TRUE(warning.empty()) << warning;
    const GradientData gd = gradients(o);
    const ClosurePoints cp = closure_values(s, o, gd);
    for (const ClosureCheck& c : own) {
      const AmplitudeFit a = fit_amplitudes(gd, cp, c.region, s.Lx);
      ASSERT_TRUE(a.B_defined && c.amplitude_closure.B_defined);
      const double bias_A = scale * std::abs(c.amplitude_closure.A - 1),
                   bias_B = std::abs(c.amplitude_closure.B - 1);
      EXPECT_NEAR(a.A, scale, bias_A + 3 * a.A_err) << c.region << " scale " << scale;
      EXPECT_NEAR(a.B, 1.0, bias_B + 3 * a.B_err) << c.region << " scale " << scale;
    }
  }
}

// (c) Pulls (A - A_true)/A_error and (B - B_true)/B_error over 400 replicas, A_true, B_true the fit
// on the noise-free profile. At sigma_T/T = sigma_n/n = 0.2 %, sigma_q = 1 % of max|q|: mean 0
// within 3/sqrt(400) = 0.15 and variance 1 within 3 sqrt(2/399) = 0.21 (their standard errors for
// Gaussian pulls, x3). With the regressors' noise dominant as in the runs (0.4 %, q 0.2 %) the
// variance stays 1 but the mean is shifted by the fit's second-order noise bias (measured -0.1 to
// -0.25 here): only |mean| < 0.4 there.
TEST(FitIdentifiability, AmplitudePullsHaveUnitVariance) {
  const Scene s = fig2_scene(0.9);
  const StripeGrid g(s.Lx, 20, false);
  const TheoryStripes t = theory_on_stripes(s, g);
  const int replicas = 400;
  for (const Noise noise : {Noise{0.002, 0.01}, Noise{0.004, 0.002}}) {
    const bool q_dominant = noise.rel_q > noise.rel;
    const Observed exact = synthetic(t, g, s, noise, nullptr);
    const GradientData ge = gradients(exact);
    const ClosurePoints ce = closure_values(s, exact, ge);
    for (const std::string region : {"whole", "inner", "outer"}) {
      const AmplitudeFit truth = fit_amplitudes(ge, ce, region, s.Lx);
      std::mt19937_64 rng(11);
      std::vector<double> pa, pb;
      for (int r = 0; r < replicas; ++r) {
        const Observed o = synthetic(t, g, s, noise, &rng);
        const GradientData gr = gradients(o);
        const AmplitudeFit a = fit_amplitudes(gr, closure_values(s, o, gr), region, s.Lx);
        pa.push_back((a.A - truth.A) / a.A_err), pb.push_back((a.B - truth.B) / a.B_err);
      }
      const Stats sa = stats(pa), sb = stats(pb);
      const double tol_mean = q_dominant ? 3 / std::sqrt(replicas) : 0.4,
                   tol_var = 3 * std::sqrt(2.0 / (replicas - 1));
      const std::string what = fmt::format("{} at noise {}/{}", region, noise.rel, noise.rel_q);
      EXPECT_NEAR(sa.mean, 0, tol_mean) << what;
      EXPECT_NEAR(sa.var, 1, tol_var) << what;
      EXPECT_NEAR(sb.mean, 0, tol_mean) << what;
      EXPECT_NEAR(sb.var, 1, tol_var) << what;
      RecordProperty(
          fmt::format("pulls_{}_{}", region, q_dominant ? "q" : "regressors"),
          fmt::format("A {:+.3f} {:.3f} B {:+.3f} {:.3f}", sa.mean, sa.var, sb.mean, sb.var));
    }
  }
}

// (d) On noise-free data kappa_eff = -q/T' equals kappa_cl + mu_cl n'/T' at the same stripes up to
// the discretisation error: the difference falls as h^2 (by 9 when the stripes are 3 times
// narrower, between 5 and 15 allowed), and at h = 1 stays within twice its Richardson estimate
// (9/8) |d(h) - d(h/3)|. Both converge to the continuum's own kappa + mu (dn/dT)_P at the stripe
// centre (error down by more than 5).
TEST(FitIdentifiability, EffectiveConductivityIsTheClosuresUpToDiscretisation) {
  const Scene s = fig2_scene(0.9);
  const SteadySolution sol = SteadySolution::solve(s);
  ASSERT_TRUE(sol.converged()) << sol.cause();
  struct Point {
    double x, value, closure;
  };
  auto points = [&](int stripes) {
    const StripeGrid g(s.Lx, stripes, false);
    const Observed o = synthetic(theory_on_stripes(sol, g), g, s, Noise{}, nullptr);
    const GradientData gd = gradients(o);
    const EffectiveConductivity e = effective_conductivity(gd, closure_values(s, o, gd));
    std::vector<Point> p;
    for (size_t i = 0; i < e.x.size(); ++i) {
      EXPECT_TRUE(std::isfinite(e.value[i]) && e.error[i] > 0);
      p.push_back({e.x[i], e.value[i], e.closure[i]});
    }
    return p;
  };
  const auto coarse = points(20), fine = points(60);
  int compared = 0;
  for (const Point& c : coarse) {
    for (const Point& f : fine) {
      if (std::abs(f.x - c.x) > 1e-9) continue;
      ++compared;
      const double d = c.value - c.closure, df = f.value - f.closure;
      const std::string where = fmt::format("x = {}: d(h) = {:.3g}, d(h/3) = {:.3g}", c.x, d, df);
      EXPECT_LE(std::abs(d), 2 * 9.0 / 8.0 * std::abs(d - df)) << where;
      EXPECT_GT(std::abs(d / df), 5.0) << where;
      EXPECT_LT(std::abs(d / df), 15.0) << where;
      const double continuum = sol.at(c.x).kappa_eff;
      EXPECT_LT(std::abs(f.value - continuum), std::abs(c.value - continuum) / 5) << where;
      EXPECT_LT(std::abs(f.closure - continuum),
                std::abs(c.closure - continuum) / 5 + 1e-6 * continuum)
          << where;
    }
  }
  EXPECT_GE(compared, 14);
}
