// Derives the first-Sonine Enskog coefficients of continuum/enskog_sonine.hpp in d = 2 and 3 from
// the collision and collisional-transfer integrals (Chapman-Enskog as Garzo & Dufty 1999), by Gauss
// quadrature.
//
// Units m = sigma = 1, c = V/v0 with v0 = sqrt(2T), f0(V) = n v0^{-d} phi(c), phi = pi^{-d/2}
// e^{-c^2} (1 + a2 S2(c^2)), S2(x) = x^2/2 - (d+2)x/2 + d(d+2)/8, everything linear in a2. Weak
// form of the Enskog operator, s from particle 1 to 2, c1' = c1 - (1+alpha)/2 (s.g) s:
//   int psi(V1) J[f, h] = chi n^2 v0 I[(psi(c1') - psi(c1)) f(c1) h(c2)]   (I:
//   enskog_quadrature.hpp).
// Homogeneous cooling state: the energy gives zeta, the fourth moment -2 zeta <V^4> = int V^4 J
// gives a2. First order, f1 = A.grad T + B.grad n with A, B proportional to f_M S(c) c (S = c^2 -
// (d+2)/2):
//   (-zeta T d_T + L) A - (3/2) zeta A = a,   (-zeta T d_T + L) B - T (d_n zeta) A = b,
// since d_t grad T = -grad(zeta T) and zeta ~ n chi sqrt(T). Projected on V^2 V/2, with kappa_k ~
// sqrt(T), mu_k ~ T^{3/2}, L -> nu (first Sonine), this gives kappa_k = -R_a/(nu - 2 zeta) and mu_k
// = [T (d_n zeta) kappa_k - R_b]/(nu - 3 zeta/2), T d_n zeta = (T/n) zeta (1 + phi d ln chi/d phi).
// The sources R are the streaming term -V.grad f0, the pressure term -(grad p/rho).d_V f0 and the
// gradient part of the Enskog operator, int psi J1 = int (s.g)[psi(V1') - psi(V1)] f0(V1)[(s.grad
// chi)/2 f0(V2)
// + chi s.grad f0(V2)]. The collisional transfer flux -1/2 int (s.g) s [psi(V1') - psi(V1)] f2
// (pair along s, midpoint chi) gives p* from psi = V, and from psi = V^2/2 the f1 part of kappa, mu
// and the temperature-gradient part of kappa (the density gradient cancels across the pair).
#include <gtest/gtest.h>

#include <cmath>

#include "continuum/enskog_sonine.hpp"
#include "enskog_quadrature.hpp"

namespace eq = enskog_quadrature;

namespace {

// Each integral as its a2^0 and a2^1 parts.
struct Integrals {
  double energy[2], fourth[2], heat_relax[2], grad_T[2], grad_n[2], transfer_f1[2], transfer_T[2],
      momentum[2];
};
struct Moments {
  double c2[2], c4[2], c4_dT[2], c4S,
      S2c2;  // <c^2>, <c^4>, <c^4 tau>, Maxwellian <c^4 S>, <S^2 c^2>
};

template <int D>
double sonine2(double x) {
  return x * x / 2.0 - (D + 2) * x / 2.0 + D * (D + 2) / 8.0;
}
// tau = T d_T f0 in units of n v0^{-d} pi^{-d/2} e^{-c^2}: (x - d/2) (1 + a2 S2) - a2 x S2'(x); its
// a2 part:
template <int D>
double tau_a2(double x) {
  return (x - D / 2.0) * sonine2<D>(x) - x * (x - (D + 2) / 2.0);
}

template <int D>
Moments moments() {
  const auto m = eq::one_particle<D, 8>([](const eq::Vec<D>& c) {
    const double x = eq::dot<D>(c, c), S = x - (D + 2) / 2.0;
    return std::array<double, 8>{x,
                                 x * sonine2<D>(x),
                                 x * x,
                                 x * x * sonine2<D>(x),
                                 x * x * (x - D / 2.0),
                                 x * x * tau_a2<D>(x),
                                 x * x * S,
                                 S * S * x};
  });
  return {{m[0], m[1]}, {m[2], m[3]}, {m[4], m[5]}, m[6], m[7]};
}

template <int D>
Integrals integrals(double alpha, int nh = 8, int nl = 7, int nt = 24) {
  const double beta = (1.0 + alpha) / 2.0, h = (D + 2) / 2.0;
  const auto v = eq::collision<D, 16>(
      [&](const eq::Pair<D>& p) {
        eq::Vec<D> c1p = p.c1;
        for (int i = 0; i < D; ++i) c1p[i] -= beta * p.sg * p.s[i];
        const double x1 = eq::dot<D>(p.c1, p.c1), x2 = eq::dot<D>(p.c2, p.c2),
                     xp = eq::dot<D>(c1p, c1p);
        const double w1 = sonine2<D>(x1), w2 = sonine2<D>(x2);  // a2 parts of phi(c1), phi(c2)
        const double de = xp - x1, de4 = xp * xp - x1 * x1;
        // psi = S(c) c against the trial function S(c) c of particle 2 and of particle 1
        const double dpsi2 =
            ((xp - h) * eq::dot<D>(c1p, p.c2) - (x1 - h) * eq::dot<D>(p.c1, p.c2)) * (x2 - h);
        const double dpsi1 = ((xp - h) * eq::dot<D>(c1p, p.c1) - (x1 - h) * x1) * (x1 - h);
        const double dq =
            xp * eq::dot<D>(c1p, p.s) - x1 * eq::dot<D>(p.c1, p.s);  // s.(c^2 c) gained
        const double s1 = (x1 - h) * eq::dot<D>(p.c1, p.s), s2 = (x2 - h) * eq::dot<D>(p.c2, p.s);
        const double t1 = x1 - D / 2.0, t2 = x2 - D / 2.0;
        return std::array<double, 16>{de,
                                      de * (w1 + w2),
                                      de4,
                                      de4 * (w1 + w2),  // zeta, a2
                                      dpsi2 + dpsi1,
                                      dpsi2 * w1 + dpsi1 * w2,  // nu
                                      dq * t2,
                                      dq * (tau_a2<D>(x2) + t2 * w1),  // J1 grad T
                                      dq,
                                      dq * (w1 + w2),  // J1 grad n
                                      de * (s2 + s1),
                                      de * (s2 * w1 + s1 * w2),  // transfer with f1
                                      de * (t2 - t1),            // transfer across grad T
                                      de * (tau_a2<D>(x2) - tau_a2<D>(x1) + t2 * w1 - t1 * w2),
                                      -beta * p.sg,
                                      -beta * p.sg * (w1 + w2)};  // transfer of momentum
      },
      nh, nl, nt);
  Integrals r;
  double* out[8] = {r.energy, r.fourth,      r.heat_relax, r.grad_T,
                    r.grad_n, r.transfer_f1, r.transfer_T, r.momentum};
  for (int k = 0; k < 8; ++k) out[k][0] = v[2 * k], out[k][1] = v[2 * k + 1];
  return r;
}

// The coefficients assembled from the integrals; a2 is the derived one unless a2_set >= -1 (then
// a2_set).
template <int D>
granflux::ReducedCoefficients<double> derive(const Integrals& I, const Moments& M, double phi,
                                             double chi, double phi_dlnchi, bool with_zeta,
                                             double* a2_out, double a2_set = -2.0) {
  const double d = D;
  const double K = std::sqrt(2.0) * (d + 2) / 8 * std::tgamma(d / 2) *
                   std::pow(eq::kPi, -(d - 1) / 2);  // v0 eta0/T
  const double vd =
      std::pow(eq::kPi, d / 2) / (std::pow(2.0, d) * std::tgamma(d / 2 + 1));  // phi = n vd
  // -2 zeta <c^4> = chi n v0 I[de4] with zeta = -(2/d) chi n v0 I[de], linearised in a2
  const double a2d = (I.fourth[0] - 4 / d * I.energy[0] * M.c4[0]) /
                     (4 / d * (I.energy[1] * M.c4[0] + I.energy[0] * M.c4[1]) - I.fourth[1]);
  if (a2_out) *a2_out = a2d;
  const double a2 = a2_set >= -1.0 ? a2_set : a2d;
  auto lin = [a2](const double* x) { return x[0] + a2 * x[1]; };
  const double nchi = phi * chi / vd;
  granflux::ReducedCoefficients<double> r;
  r.zeta_star = -2 / d * K * chi * lin(I.energy);
  r.nu_kappa = -K * chi * lin(I.heat_relax) / M.S2c2;
  const double p1 = -lin(I.momentum) / (d * vd);  // p* - 1 = p1 phi chi
  r.p_star = 1 + p1 * phi * chi;
  const double zd = with_zeta ? r.zeta_star : 0.0;
  const double units = 2 * (d - 1) / (d * (d + 2));  // n T / (kappa0 nu0)
  // -R_a/(n T): streaming (2/d)<c^4 tau>, pressure -p* (d+2)/d <c^2>, Enskog gradient term
  const double ra =
      2 / d * lin(M.c4_dT) - r.p_star * (d + 2) / d * lin(M.c2) - 2 / d * nchi * lin(I.grad_T);
  r.kappa_k = units * ra / (r.nu_kappa - 2 * zd);
  const double dphip = 1 + p1 * phi * chi * (2 + phi_dlnchi);  // d(phi p*)/d phi
  const double rb = 2 / d * lin(M.c4) - dphip * (d + 2) / d * lin(M.c2) -
                    2 / d * nchi * (1 + phi_dlnchi / 2) * lin(I.grad_n);
  r.mu_k = ((1 + phi_dlnchi) * r.zeta_star * r.kappa_k + units * rb) / (r.nu_kappa - 1.5 * zd);
  // f1 = -K_A f_M S V with K_A fixed by kappa_k; the a2 part of f0 f1 integrates to zero (checked
  // below)
  const double enh = 1 - nchi * lin(I.transfer_f1) / (2 * M.c4S);
  r.kappa =
      r.kappa_k * enh + (d - 1) / (d * d * (d + 2) * K) * nchi * nchi / chi * lin(I.transfer_T);
  r.mu = r.mu_k * enh;
  return r;
}

void expect_close(double derived, double closed, const char* what, double alpha, double phi) {
  EXPECT_NEAR(derived, closed, 1e-8 * std::max(std::abs(closed), 1e-3))
      << what << " alpha=" << alpha << " phi=" << phi;
}

// Any positive chi and log-derivative will do: the integrals do not depend on them.
double some_chi(double phi) { return 1.0 + 2.5 * phi + 3.0 * phi * phi; }
double some_phi_dlnchi(double phi) { return phi * (2.5 + 6.0 * phi) / some_chi(phi); }

template <int D>
void check_dimension() {
  const Moments M = moments<D>();
  for (double alpha : {0.5, 0.7, 0.9, 0.99, 1.0}) {
    const Integrals I = integrals<D>(alpha);
    // f0 f1 in the energy transfer: its a2 part vanishes, so the enhancement carries no a2
    EXPECT_NEAR(I.transfer_f1[1], 0.0, 1e-12 * std::abs(I.transfer_f1[0])) << alpha;
    for (double phi : {0.05, 0.3, 0.6}) {
      const double c = some_chi(phi), pdl = some_phi_dlnchi(phi);
      double a2 = 0;
      const auto got = derive<D>(I, M, phi, c, pdl, true, &a2);
      expect_close(a2, granflux::sonine_a2(alpha, D), "a2", alpha, phi);
      const auto want = granflux::enskog_sonine<double>(D, phi, c, pdl, alpha,
                                                        granflux::sonine_a2(alpha, D), true);
      expect_close(got.p_star, want.p_star, "p*", alpha, phi);
      expect_close(got.zeta_star, want.zeta_star, "zeta*", alpha, phi);
      expect_close(got.nu_kappa, want.nu_kappa, "nu*", alpha, phi);
      expect_close(got.kappa_k, want.kappa_k, "kappa_k*", alpha, phi);
      expect_close(got.mu_k, want.mu_k, "mu_k*", alpha, phi);
      expect_close(got.kappa, want.kappa, "kappa*", alpha, phi);
      expect_close(got.mu, want.mu, "mu*", alpha, phi);
      // The reduction to Jenkins-Richman: a2 = 0, zeta* out of the denominators
      const auto jr = derive<D>(I, M, phi, c, pdl, false, nullptr, 0.0);
      const auto jr_want = granflux::enskog_sonine<double>(D, phi, c, pdl, alpha, 0.0, false);
      expect_close(jr.kappa, jr_want.kappa, "kappa* (a2 = 0, no zeta*)", alpha, phi);
      expect_close(jr.mu, jr_want.mu, "mu* (a2 = 0, no zeta*)", alpha, phi);
    }
  }
}

}  // namespace

TEST(EnskogDerivation, TwoDimensions) { check_dimension<2>(); }
TEST(EnskogDerivation, ThreeDimensions) { check_dimension<3>(); }

// The one-particle moments are the Gaussian ones, and finer rules change the collision integrals
// only at rounding level: the quadrature is exact for these polynomials (theta to rounding).
TEST(EnskogDerivation, QuadratureIsConverged) {
  const Moments M = moments<3>();
  EXPECT_NEAR(M.c2[0], 1.5, 1e-13);
  EXPECT_NEAR(M.c4[0], 15.0 / 4.0, 1e-13);
  EXPECT_NEAR(M.c4[1], 15.0 / 4.0, 1e-13);  // <c^4> = d(d+2)/4 (1 + a2)
  EXPECT_NEAR(M.S2c2, 15.0 / 4.0, 1e-13);
  const Integrals a = integrals<3>(0.7), b = integrals<3>(0.7, 10, 9, 32);
  const double* pa = &a.energy[0];
  const double* pb = &b.energy[0];
  for (int k = 0; k < 16; ++k) EXPECT_NEAR(pa[k], pb[k], 1e-12 * (1.0 + std::abs(pb[k]))) << k;
}

// The published three-dimensional expressions, grouped as MFIX's GD_99 theory writes them (Sonine
// coefficient c* = 2 a2, kinetic kappa with 1 + (1 + p*) c*/2 and (1/2 (1 + alpha) - 5/(3 (1 +
// alpha))) c*), equal the d-dimensional forms at d = 3. MFIX has phi d chi/d phi where the
// derivation (and this check) has phi d ln chi/d phi, in the zeta* kappa_k* term and the last term
// of mu.
TEST(EnskogDerivation, ThreeDimensionalPublishedForm) {
  for (double alpha : {0.5, 0.8, 0.95})
    for (double phi : {0.1, 0.4}) {
      const double c = some_chi(phi), pdl = some_phi_dlnchi(phi),
                   a2 = granflux::sonine_a2(alpha, 3);
      const double cs = 2 * a2, ps = 1 + 2 * (1 + alpha) * phi * c;
      const double a3 = 81 - 17 * alpha + 30 * alpha * alpha * (1 - alpha);
      EXPECT_NEAR(cs, 32 * (1 - alpha) * (1 - 2 * alpha * alpha) / a3, 1e-15);
      const double z = 5.0 / 12 * c * (1 - alpha * alpha) * (1 + 3.0 / 32 * cs);
      const double nu =
          c / 3 * (1 + alpha) * (1 + 33.0 / 16 * (1 - alpha) + (19 - 3 * alpha) / 1024 * cs);
      const double kk = 2.0 / 3 *
                        (1 + 0.5 * (1 + ps) * cs +
                         0.6 * phi * c * (1 + alpha) * (1 + alpha) *
                             (2 * alpha - 1 + (0.5 * (1 + alpha) - 5 / (3 * (1 + alpha))) * cs)) /
                        (nu - 2 * z);
      const double k = kk * (1 + 1.2 * phi * c * (1 + alpha)) +
                       256.0 / 25 / eq::kPi * phi * phi * c * (1 + alpha) * (1 + 7.0 / 32 * cs);
      const double dphip = 1 + 2 * (1 + alpha) * phi * c * (2 + pdl);
      const double mk = 2 *
                        ((1 + pdl) * z * kk + dphip / 3 * cs -
                         0.8 * phi * c * (1 + pdl / 2) * (1 + alpha) *
                             (alpha * (1 - alpha) + 0.25 * (4.0 / 3 + alpha * (1 - alpha)) * cs)) /
                        (2 * nu - 3 * z);
      const auto r = granflux::enskog_sonine<double>(3, phi, c, pdl, alpha, a2, true);
      expect_close(r.p_star, ps, "p*", alpha, phi);
      expect_close(r.zeta_star, z, "zeta*", alpha, phi);
      expect_close(r.nu_kappa, nu, "nu*", alpha, phi);
      expect_close(r.kappa_k, kk, "kappa_k*", alpha, phi);
      expect_close(r.kappa, k, "kappa*", alpha, phi);
      expect_close(r.mu, mk * (1 + 1.2 * phi * c * (1 + alpha)), "mu*", alpha, phi);
    }
}
