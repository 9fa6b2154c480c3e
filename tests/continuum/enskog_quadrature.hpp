// Gauss rules (Golub-Welsch) and the Enskog binary-collision integral
//   I[F] = int dc1 dc2 dsigma Theta(s.g) (s.g) pi^{-d} exp(-c1^2 - c2^2) F(c1, c2, s),  g = c1 -
//   c2,
// for polynomial F in d dimensions, in centre-of-mass G = (c1 + c2)/2 and relative g variables.
#pragma once
#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace enskog_quadrature {

inline constexpr double kPi = std::numbers::pi;

struct Rule {
  std::vector<double> x, w;
};

// Nodes are the eigenvalues of the Jacobi matrix (diagonal a, off-diagonal b), weights mu0 times
// the squared first components of its eigenvectors.
inline Rule golub_welsch(const std::vector<double>& a, const std::vector<double>& b, double mu0) {
  const int n = static_cast<int>(a.size());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) J(i, i) = a[i];
  for (int i = 0; i + 1 < n; ++i) J(i, i + 1) = J(i + 1, i) = b[i];
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(J);
  Rule r;
  for (int k = 0; k < n; ++k) {
    r.x.push_back(es.eigenvalues()[k]);
    r.w.push_back(mu0 * es.eigenvectors()(0, k) * es.eigenvectors()(0, k));
  }
  return r;
}

// Weight exp(-s x^2) on the real line (Hermite recurrence, scaled).
inline Rule hermite(int n, double s) {
  std::vector<double> a(n, 0.0), b(n - 1);
  for (int k = 0; k + 1 < n; ++k) b[k] = std::sqrt((k + 1) / 2.0);
  Rule r = golub_welsch(a, b, std::sqrt(kPi));
  for (double& x : r.x) x /= std::sqrt(s);
  for (double& w : r.w) w /= std::sqrt(s);
  return r;
}

// Weight t^s exp(-t) on (0, inf) (generalised Laguerre recurrence).
inline Rule laguerre(int n, double s) {
  std::vector<double> a(n), b(n - 1);
  for (int k = 0; k < n; ++k) a[k] = 2.0 * k + s + 1.0;
  for (int k = 0; k + 1 < n; ++k) b[k] = std::sqrt((k + 1.0) * (k + 1.0 + s));
  return golub_welsch(a, b, std::tgamma(s + 1.0));
}

// Weight 1 on (lo, hi) (Legendre recurrence, mapped).
inline Rule legendre(int n, double lo, double hi) {
  std::vector<double> a(n, 0.0), b(n - 1);
  for (int k = 0; k + 1 < n; ++k) b[k] = (k + 1.0) / std::sqrt(4.0 * (k + 1.0) * (k + 1.0) - 1.0);
  Rule r = golub_welsch(a, b, 2.0);
  for (double& x : r.x) x = lo + (hi - lo) * (x + 1.0) / 2.0;
  for (double& w : r.w) w *= (hi - lo) / 2.0;
  return r;
}

inline double sphere_area(int m) {
  return 2.0 * std::pow(kPi, m / 2.0) / std::tgamma(m / 2.0);
}  // |S^{m-1}|

template <int D>
using Vec = std::array<double, D>;

template <int D>
double dot(const Vec<D>& a, const Vec<D>& b) {
  double s = 0.0;
  for (int i = 0; i < D; ++i) s += a[i] * b[i];
  return s;
}

// One collision: velocities before, unit vector s from particle 1 to 2, and sg = s.(c1 - c2).
template <int D>
struct Pair {
  Vec<D> c1, c2, s;
  double sg;
};

// Visits the tensor-product Hermite nodes of R^D (weight exp(-s x^2) per component).
template <int D, class Visit>
void hermite_grid(const Rule& h, Visit visit) {
  const int n = static_cast<int>(h.x.size());
  std::array<int, D> idx{};
  for (;;) {
    Vec<D> x;
    double w = 1.0;
    for (int i = 0; i < D; ++i) x[i] = h.x[idx[i]], w *= h.w[idx[i]];
    visit(x, w);
    int i = 0;
    while (i < D && ++idx[i] == n) idx[i++] = 0;
    if (i == D) return;
  }
}

// int dc pi^{-D/2} exp(-c^2) F(c), exact for polynomials of degree < 2 nh per component.
template <int D, int K, class F>
std::array<double, K> one_particle(F f, int nh = 8) {
  std::array<double, K> sum{};
  hermite_grid<D>(hermite(nh, 1.0), [&](const Vec<D>& c, double w) {
    const std::array<double, K> v = f(c);
    for (int k = 0; k < K; ++k) sum[k] += w * v[k];
  });
  for (double& s : sum) s *= std::pow(kPi, -D / 2.0);
  return sum;
}

// I[F] for K polynomial integrands at once. Rotational invariance puts g along e1 (factor
// |S^{D-1}|) and s in the (e1, e2) plane at angle theta (factor |S^{D-2}| sin^{D-2} theta, the rest
// of its sphere absorbed by rotating G). exp(-2G^2) is Hermite in each component of G. In |g|, with
// weight g^{D-1} exp(-g^2/2), the even and odd parts of the (polynomial) integrand in g go to
// generalised Laguerre rules in t = g^2/2; theta on (0, pi/2) is Gauss-Legendre (an entire
// integrand).
template <int D, int K, class F>
std::array<double, K> collision(F f, int nh = 8, int nl = 7, int nt = 24) {
  static_assert(D >= 2);
  const Rule h = hermite(nh, 2.0), even = laguerre(nl, (D - 2) / 2.0),
             odd = laguerre(nl, (D - 1) / 2.0);
  const Rule th = legendre(nt, 0.0, kPi / 2.0);
  std::array<double, K> sum{};
  auto at = [&](const Vec<D>& G, double g, const Vec<D>& s, double ct) {
    Pair<D> p{G, G, s, g * ct};
    p.c1[0] += g / 2.0;
    p.c2[0] -= g / 2.0;
    std::array<double, K> v = f(p);
    for (double& x : v) x *= p.sg;
    return v;
  };
  hermite_grid<D>(h, [&](const Vec<D>& G, double wG) {
    for (size_t j = 0; j < th.x.size(); ++j) {
      const double ct = std::cos(th.x[j]), st = std::sin(th.x[j]);
      Vec<D> s{};
      s[0] = ct;
      s[1] = st;
      const double wt = wG * th.w[j] * std::pow(st, D - 2);
      for (int parity = 0; parity < 2; ++parity) {
        const Rule& r = parity == 0 ? even : odd;
        for (size_t l = 0; l < r.x.size(); ++l) {
          const double g = std::sqrt(2.0 * r.x[l]);
          const double wg = parity == 0 ? std::pow(2.0, (D - 2) / 2.0) * r.w[l]
                                        : std::pow(2.0, (D - 1) / 2.0) * r.w[l] / g;
          const auto vp = at(G, g, s, ct), vm = at(G, -g, s, ct);
          const double sign = parity == 0 ? 1.0 : -1.0;
          for (int k = 0; k < K; ++k) sum[k] += wt * wg * 0.5 * (vp[k] + sign * vm[k]);
        }
      }
    }
  });
  const double c = std::pow(kPi, -D) * sphere_area(D) * sphere_area(D - 1);
  for (double& x : sum) x *= c;
  return sum;
}

}  // namespace enskog_quadrature
