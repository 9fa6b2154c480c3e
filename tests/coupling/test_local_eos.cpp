// The local equation-of-state test on synthetic stripes of known truth: exact on noiseless data
// (the amplitude of p* - 1, the resolution from the noncentral chi^2), its delta-method errors
// against finite differences, chi^2 following chi2_dof under the null with known errors and with
// jackknife pseudo-values, and closure.eos swapping p* alone (Henderson's p* = (1 + phi^2/8)/(1 -
// phi)^2 at alpha = 1 as the independent value).
#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "continuum/closure_registry.hpp"
#include "core/error.hpp"
#include "core/scene_edit.hpp"
#include "core/units.hpp"
#include "coupling/compare/chi2_test.hpp"
#include "coupling/compare/local_eos.hpp"
#include "tests/coupling/synthetic_runs.hpp"

using namespace granflux;

namespace {
constexpr int kStripes = 20;
const Scene& scene() {
  static const Scene s = synthetic_runs::fig2_scene(0.9);
  return s;
}

// Stripes of a smooth profile phi(x) from 0.2 to 0.55 at constant pressure, p = n T (1 + amp (p* -
// 1)). Relative errors rel on T, n and p. groups > 0: jackknife pseudo-values with a correlation
// rho between each stripe's T, n and p (as in a run: a dense stripe is cool), whose mean is the
// value.
Observed stripes(double amp, double rel, std::mt19937_64* rng, int groups = 0, double rho = 0.6) {
  const auto closure = make_closure(scene());
  Observed o;
  o.grid = StripeGrid(scene().Lx, kStripes, false);
  std::normal_distribution<double> gauss;
  for (int k = 0; k < kStripes; ++k) {
    const double x = o.grid.centre(k) / (scene().Lx / 2);
    const double phi = 0.2 + 0.35 * (1 - x * x), n = number_density(phi);
    const double ps = closure->eos().pstar(phi), T = 1.0 / (n * ps);  // P = 1
    const double truth[3] = {T, n, n * T * (1 + amp * (ps - 1))};
    double v[3] = {truth[0], truth[1], truth[2]};
    o.f.push_back(1.0);
    if (groups > 0) {
      for (int f : {0, 1, 4}) o.samples.field[f].resize(groups);
      double sum[3] = {0, 0, 0};
      std::vector<std::array<double, 3>> y(groups);
      for (int g = 0; g < groups; ++g) {
        const double common = gauss(*rng);
        for (int c = 0; c < 3; ++c) {
          const double z = std::sqrt(rho) * common + std::sqrt(1 - rho) * gauss(*rng);
          y[g][c] =
              truth[c] * (1 + rel * std::sqrt(static_cast<double>(groups)) * (c == 0 ? -z : z));
          sum[c] += y[g][c] / groups;
        }
      }
      const int fields[3] = {0, 1, 4};
      for (int g = 0; g < groups; ++g)
        for (int c = 0; c < 3; ++c) o.samples.field[fields[c]][g].push_back(y[g][c]);
      for (int c = 0; c < 3; ++c) v[c] = sum[c];
    } else if (rng) {
      for (int c = 0; c < 3; ++c) v[c] = truth[c] * (1 + rel * gauss(*rng));
    }
    o.T.push_back(v[0]), o.n.push_back(v[1]), o.p.push_back(v[2]);
    o.T_err.push_back(rel * truth[0]), o.n_err.push_back(rel * truth[1]),
        o.p_err.push_back(rel * truth[2]);
  }
  o.samples.groups = groups;
  return o;
}
}  // namespace

TEST(LocalEos, NoiselessDataGiveTheAmplitudeAndTheNoncentralResolution) {
  for (double amp : {1.0, 1.07}) {
    const LocalEosTest t = local_eos_test(scene(), stripes(amp, 0.01, nullptr), 2.0);
    ASSERT_EQ(t.x.size(), 16u);  // 20 stripes of width 1, two on each side within the wall layer
    EXPECT_NEAR(t.amplitude, amp, 1e-12);
    // Known errors: chi^2 is the noncentrality (amp - 1)^2 / sigma_amp^2 of the one direction the
    // data moved along, and the resolution is where that noncentrality reaches the half-power
    // value.
    EXPECT_NEAR(t.test.chi2_raw, std::pow((amp - 1) / t.amplitude_err, 2),
                1e-9 * (1 + t.test.chi2_raw));
    EXPECT_NEAR(t.test.resolution,
                std::sqrt(half_power_noncentrality(t.test.dof)) * t.amplitude_err, 1e-12);
    EXPECT_EQ(t.test.dof, 16);
  }
}

TEST(LocalEos, DeltaMethodErrorsMatchFiniteDifferences) {
  const Observed o = stripes(1.0, 0.01, nullptr);
  const LocalEosTest t = local_eos_test(scene(), o, 2.0);
  const auto closure = make_closure(scene());
  for (size_t i = 0; i < t.x.size(); ++i) {
    const int k = o.grid.index(t.x[i]);
    auto residual = [&](double T, double n, double p) {
      return p / (n * T) - closure->eos().pstar(area_fraction(n));
    };
    double var = 0;
    const double v[3] = {o.T[k], o.n[k], o.p[k]}, e[3] = {o.T_err[k], o.n_err[k], o.p_err[k]};
    for (int c = 0; c < 3; ++c) {
      double up[3] = {v[0], v[1], v[2]}, dn[3] = {v[0], v[1], v[2]};
      const double h = 1e-6 * v[c];
      up[c] += h, dn[c] -= h;
      const double d = (residual(up[0], up[1], up[2]) - residual(dn[0], dn[1], dn[2])) / (2 * h);
      var += d * d * e[c] * e[c];
    }
    EXPECT_NEAR(t.residual_err[i], std::sqrt(var), 1e-6 * std::sqrt(var));
  }
}

TEST(LocalEos, ChiSquareFollowsItsNullWithKnownErrors) {
  // 400 replicas: the mean of chi2/dof has sd sqrt(2/(dof R)); its variance (2/dof) is checked to 4
  // sd of a sample variance, sqrt(2/(R-1)) relative to it.
  std::mt19937_64 rng(11);
  const int R = 400;
  double sum = 0, sum2 = 0;
  std::vector<double> p;
  int dof = 0;
  for (int r = 0; r < R; ++r) {
    const LocalEosTest t = local_eos_test(scene(), stripes(1.0, 0.01, &rng), 2.0);
    dof = t.test.dof;
    sum += t.test.chi2_raw / dof, sum2 += std::pow(t.test.chi2_raw / dof, 2),
        p.push_back(t.test.p_value);
  }
  // Gaussian noise passed through p/(nT): the delta method's bias is O(rel^2) = 1e-4, far below 4
  // sd.
  const double mean = sum / R, var = sum2 / R - mean * mean;
  EXPECT_NEAR(mean, 1.0, 4 * std::sqrt(2.0 / dof / R));
  EXPECT_NEAR(var, 2.0 / dof, 4 * std::sqrt(2.0 / (R - 1)) * 2.0 / dof);
  EXPECT_GT(synthetic_runs::ks_uniform_p(p), 0.01);
}

TEST(LocalEos, CalibratedPValuesAreUniformWithJackknifeSamples) {
  // 16 residuals. 32 groups: Hotelling's F gives the p-value; 12 groups: the correlations between
  // stripes are shrunk and the p-value comes from the Monte Carlo null. 200 replicas each (or
  // GRANFLUX_NULL_REPLICAS), KS p > 0.01, and the calibrated chi2/dof within 4 sd of 1.
  const char* env = std::getenv("GRANFLUX_NULL_REPLICAS");
  const int R = env ? std::max(20, std::atoi(env)) : 200;
  for (int groups : {32, 12}) {
    std::mt19937_64 rng(5);
    std::vector<double> p;
    double mean = 0;
    int dof = 0;
    for (int r = 0; r < R; ++r) {
      const LocalEosTest t = local_eos_test(scene(), stripes(1.0, 0.01, &rng, groups), 2.0, 300);
      p.push_back(t.test.p_value), mean += t.test.chi2_dof() / R, dof = t.test.dof;
    }
    const double ks = synthetic_runs::ks_uniform_p(p);
    std::printf("%d groups: mean calibrated chi2/dof %.3f (dof %d), KS p %.3f\n", groups, mean, dof,
                ks);
    EXPECT_GT(ks, 0.01) << groups << " groups";
    EXPECT_NEAR(mean, 1.0, 4 * std::sqrt(2.0 / dof / R)) << groups << " groups";
  }
}

TEST(LocalEos, ClosureEosSwapsTheEquationOfStateAlone) {
  // elastic-enskog's own p* is the elastic one: Henderson's (1 + phi^2/8)/(1 - phi)^2.
  const Scene own = with_overrides(scene(), {"closure.name=\"elastic-enskog\""});
  const Scene swapped = with_overrides(own, {"closure.eos=\"garzo-dufty\""});
  const auto a = make_closure(own), b = make_closure(swapped);
  for (double phi : {0.1, 0.4, 0.6}) {
    const double henderson = (1 + phi * phi / 8) / std::pow(1 - phi, 2);
    EXPECT_NEAR(a->eos().pstar(phi), henderson, 1e-14 * henderson);
    // garzo-dufty's p* = 1 + (1 + alpha) phi chi at alpha = 0.9
    EXPECT_NEAR(b->eos().pstar(phi) - 1, 0.95 * (henderson - 1), 1e-13);
    EXPECT_EQ(a->transport(number_density(phi), 1.0).kappa(),
              b->transport(number_density(phi), 1.0).kappa());
  }
  EXPECT_EQ(a->eos_from(), "elastic-enskog");
  EXPECT_EQ(b->eos_from(), "garzo-dufty");
  EXPECT_EQ(local_eos_test(swapped, stripes(1.0, 0.01, nullptr), 2.0).eos_from, "garzo-dufty");
  try {
    make_closure(with_overrides(own, {"closure.eos=\"no-such\""}));
    FAIL() << "an unknown closure.eos was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("closure.eos = \"no-such\""), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(make_closure(with_overrides(own, {"closure.eos=\"constant\""})), InputError);
}
