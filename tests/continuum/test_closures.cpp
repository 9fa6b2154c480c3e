// Closures against hand-computed values, the reductions of docs/design.md §6, and AD against finite
// differences.
#include <gtest/gtest.h>

#include <cmath>

#include "continuum/closure_registry.hpp"
#include "continuum/enskog_sonine.hpp"

using namespace granflux;

namespace {
std::unique_ptr<Closure> closure(const std::string& name, double alpha,
                                 ChiKind chi = ChiKind::Henderson) {
  ClosureParams p;
  p.alpha = alpha;
  p.chi = chi;
  p.spec.name = name;
  p.spec.kappa = 1.3;
  p.spec.mu_value = 0.2;
  return make_closure(p);
}
double n_of(double phi) { return number_density(phi); }
}  // namespace

// Values of the paper's Eq. (8) and zeta computed by hand (Python, outside this code base).
TEST(JenkinsRichman, PaperEquation8AtTabulatedPoints) {
  struct Row {
    double phi, alpha, T, chi, kappa, zeta;
  };
  const Row rows[] = {
      {0.4, 0.9, 1.0, 2.2916666666666665, 2.2328029132604974, -0.200179778795519},
      {0.1, 0.6, 0.01, 1.1805555555555556, 0.05715403553673991, -2.171008765246459e-05},
      {0.6, 0.99, 0.0025, 4.609374999999999, 0.42411311645816246, -1.1860494754902657e-05}};
  for (const Row& r : rows) {
    EXPECT_NEAR(henderson_chi(r.phi), r.chi, 1e-14 * r.chi);
    auto c = closure("jenkins-richman", r.alpha);
    auto t = c->transport(n_of(r.phi), r.T);
    EXPECT_NEAR(t.kappa(), r.kappa, 1e-13 * r.kappa);
    EXPECT_NEAR(t.zeta, r.zeta, 1e-13 * std::abs(r.zeta));
  }
}

TEST(Sonine, A2MatchesPublishedValue) { EXPECT_NEAR(sonine_a2(0.9, 2), -0.0268616301110, 1e-12); }

TEST(GarzoDufty, ReducesToJenkinsRichmanKappaWithoutA2AndZeta) {
  for (double alpha : {0.6, 0.8, 0.9, 0.99})
    for (double phi : {0.01, 0.2, 0.4, 0.6}) {
      auto jr = closure("jenkins-richman", alpha)->transport(n_of(phi), 1.7);
      auto red = enskog_sonine<double>(2, phi, ChiKind::Henderson, alpha, 0.0, false);
      EXPECT_NEAR(kappa0(1.7) * red.kappa, jr.kappa(), 1e-13 * jr.kappa()) << alpha << " " << phi;
      EXPECT_NEAR(kappa0(1.7) * red.kappa_k, jr.kappa_kinetic, 1e-13 * jr.kappa())
          << alpha << " " << phi;
    }
}

TEST(GarzoDufty, ZetaWithA2ZeroIsThePapersZeta) {
  for (double phi : {0.05, 0.4}) {
    auto red = enskog_sonine<double>(2, phi, ChiKind::Henderson, 0.8, 0.0, true);
    const double T = 0.3, n = n_of(phi);
    auto jr = closure("jenkins-richman", 0.8)->transport(n, T);
    EXPECT_NEAR(zeta_from_reduced(red.zeta_star, n, T), jr.zeta, 1e-13 * std::abs(jr.zeta));
  }
}

TEST(GarzoDufty, ElasticLimitIsEnskogKappa) {
  for (double phi : {0.01, 0.3, 0.6}) {
    const double c = henderson_chi(phi), T = 0.8;
    const double expect =
        kappa0(T) * (1.0 / c + 3.0 * phi + (9.0 / 4.0 + 4.0 / kPi) * phi * phi * c);
    auto gd = closure("garzo-dufty", 1.0)->transport(n_of(phi), T);
    auto ee = closure("elastic-enskog", 0.9)->transport(n_of(phi), T);
    EXPECT_NEAR(gd.kappa(), expect, 1e-13 * expect);
    EXPECT_NEAR(ee.kappa(), expect, 1e-13 * expect);
    EXPECT_EQ(gd.mu, 0.0);
    EXPECT_EQ(gd.zeta, 0.0);
    EXPECT_EQ(ee.mu, 0.0);
  }
}

TEST(GarzoDufty, DiluteLimitIsBreyDuftyKimSantos) {
  for (double alpha : {0.5, 0.7, 0.9, 0.99}) {
    const double a2 = sonine_a2(alpha, 2), eps = 1 - alpha * alpha;
    const double zs = 0.5 * eps * (1 + 3 * a2 / 16);
    const double nu =
        0.5 * (1 + alpha) * (0.5 + 15.0 / 8 * (1 - alpha) + (7 - 3 * alpha) * a2 / 256);
    const double ks = 0.5 * (1 + 2 * a2) / (nu - 2 * zs);
    const double ms = (2 * zs * ks + a2) / (2 * nu - 3 * zs);
    const double phi = 1e-9;
    auto red = enskog_sonine<double>(2, phi, ChiKind::Henderson, alpha, a2, true);
    EXPECT_NEAR(red.kappa, ks, 1e-7 * ks);
    EXPECT_NEAR(red.mu, ms, 1e-7 * std::abs(ms));
  }
}

// The closure's mu is the derived 2D form (test_enskog_derivation), written out here with its
// constants: mu_k* = B_mu/(nu* - 3 zeta*/2), B_mu = (1 + phi dlnchi) zeta* kappa_k* + (a2/2) d(phi
// p*)/d phi
//   - (3/8) phi chi (1 + phi dlnchi/2)(1 + alpha)[alpha(1 - alpha) + (1/3 + alpha(1 - alpha)/2)
//   a2].
TEST(GarzoDufty, MuIsTheDerivedTwoDimensionalForm) {
  for (double alpha : {0.6, 0.9})
    for (double phi : {0.1, 0.4, 0.6}) {
      const double a = alpha, a2 = sonine_a2(a, 2), c = henderson_chi(phi), T = 0.7, n = n_of(phi);
      const double pdl = phi * dlog_chi(ChiKind::Henderson, phi), pc = phi * c;
      const double zs = 0.5 * c * (1 - a * a) * (1 + 3 * a2 / 16);
      const double nu = 0.5 * c * (1 + a) * (0.5 + 15.0 / 8 * (1 - a) + (7 - 3 * a) * a2 / 256);
      const double kk =
          0.5 * (1 + 2 * a2 + 3.0 / 8 * pc * (1 + a) * (1 + a) * (2 * a - 1 + a2 * (1 + a))) /
          (nu - 2 * zs);
      const double bmu =
          (1 + pdl) * zs * kk + 0.5 * a2 * (1 + (1 + a) * pc * (2 + pdl)) -
          3.0 / 8 * pc * (1 + pdl / 2) * (1 + a) * (a * (1 - a) + (1.0 / 3 + a * (1 - a) / 2) * a2);
      const double mu = T * kappa0(T) / n * bmu / (nu - 1.5 * zs) * (1 + 0.75 * pc * (1 + a));
      const auto t = closure("garzo-dufty", alpha)->transport(n, T);
      EXPECT_NEAR(t.mu, mu, 1e-13 * std::abs(mu)) << alpha << " " << phi;
    }
}

TEST(Closures, AutomaticDerivativesMatchFiniteDifferences) {
  for (const std::string name : {"jenkins-richman", "garzo-dufty", "elastic-enskog", "constant"})
    for (ChiKind chi : {ChiKind::Henderson, ChiKind::Divergent})
      for (double phi : {0.05, 0.4, 0.75}) {
        auto c = closure(name, 0.85, chi);
        const double n = n_of(phi), T = 0.37;
        AD nA(n, 2, 0), TA(T, 2, 1);
        auto ad = c->transport(nA, TA);
        auto val = [&](double nn, double TT, int which) {
          auto t = c->transport(nn, TT);
          const double v[] = {t.kappa(), t.mu, t.zeta};
          return v[which];
        };
        const AD* parts[] = {nullptr, &ad.mu, &ad.zeta};
        const AD kap = ad.kappa();
        parts[0] = &kap;
        for (int w = 0; w < 3; ++w) {
          const double hn = 1e-6 * n, hT = 1e-6 * T;
          const double dn = (val(n + hn, T, w) - val(n - hn, T, w)) / (2 * hn);
          const double dT = (val(n, T + hT, w) - val(n, T - hT, w)) / (2 * hT);
          const double scale_n = std::abs(val(n, T, w)) / n + 1e-300,
                       scale_T = std::abs(val(n, T, w)) / T + 1e-300;
          EXPECT_NEAR(parts[w]->derivatives()[0], dn, 1e-6 * scale_n)
              << name << " phi=" << phi << " w=" << w;
          EXPECT_NEAR(parts[w]->derivatives()[1], dT, 1e-6 * scale_T)
              << name << " phi=" << phi << " w=" << w;
        }
      }
}

TEST(PairCorrelation, LogDerivativeMatchesFiniteDifferences) {
  for (ChiKind k : {ChiKind::Henderson, ChiKind::Divergent})
    for (double phi : {0.1, 0.5, 0.68, 0.75, 0.81}) {
      const double h = 1e-7;
      const double fd = (std::log(chi(k, phi + h)) - std::log(chi(k, phi - h))) / (2 * h);
      EXPECT_NEAR(dlog_chi(k, phi), fd, 1e-6 * std::abs(fd));
    }
}

TEST(EquationOfState, InversionReproducesPressure) {
  for (ChiKind k : {ChiKind::Henderson, ChiKind::Divergent})
    for (double phi : {1e-4, 0.1, 0.4, 0.7, 0.8}) {
      EquationOfState eos(0.9, k);
      const double n = n_of(phi), T = 0.02;
      const double P = eos.pressure(n, T);
      // Independent check of p = n T (1 + (1 + alpha) phi chi)
      EXPECT_NEAR(P, n * T * (1 + 1.9 * phi * chi(k, phi)), 1e-14 * P);
      bool ok = false;
      const double n2 = eos.density(T, P, &ok);
      ASSERT_TRUE(ok);
      EXPECT_NEAR(n2, n, 1e-12 * n);
      // (dn/dT)_P against a finite difference of the inversion
      const double h = 1e-6 * T;
      bool ok1, ok2;
      const double fd = (eos.density(T + h, P, &ok1) - eos.density(T - h, P, &ok2)) / (2 * h);
      EXPECT_NEAR(eos.dn_dT(n, T), fd, 1e-6 * std::abs(fd));
    }
}

TEST(Registry, UnknownClosureNamesTheAllowedOnes) {
  ClosureParams p;
  p.spec.name = "nonsense";
  try {
    make_closure(p);
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("jenkins-richman"), std::string::npos);
  }
}

TEST(Closures, TermSwitchesTakeTheClosureApart) {
  ClosureParams p;
  p.alpha = 0.9;
  p.spec.name = "jenkins-richman";
  p.spec.mu = false;
  p.spec.kappa_collisional = false;
  auto c = make_closure(p);
  auto full = closure("jenkins-richman", 0.9)->transport(n_of(0.4), 1.0);
  auto t = c->transport(n_of(0.4), 1.0);
  EXPECT_EQ(t.mu, 0.0);
  EXPECT_EQ(t.kappa(), full.kappa_kinetic);
  EXPECT_EQ(t.zeta, full.zeta);
}

// The divergent chi joins Henderson with continuous value and slope, and diverges like 1/(phi_c -
// phi).
TEST(PairCorrelation, DivergentBranchIsC1AtFreezingAndDivergesAtJamming) {
  const double pf = kDivergentFreezing, h = 1e-6;
  EXPECT_NEAR(chi(ChiKind::Divergent, pf + 1e-12), henderson_chi(pf), 1e-9 * henderson_chi(pf));
  const double left = (henderson_chi(pf) - henderson_chi(pf - h)) / h;
  const double right = (chi(ChiKind::Divergent, pf + h) - chi(ChiKind::Divergent, pf + 1e-12)) / h;
  EXPECT_NEAR(right, left, 1e-4 * left);
  // (phi_c - phi) chi tends to a constant as phi -> phi_c
  const double g1 = 1e-4, g2 = 1e-6;
  const double r1 = g1 * chi(ChiKind::Divergent, kDivergentJamming - g1);
  const double r2 = g2 * chi(ChiKind::Divergent, kDivergentJamming - g2);
  EXPECT_NEAR(r1, r2, 1e-3 * r2);
}
