// Synthetic measurements for the coupling tests: the Fig. 2 scene (N = 256, Lx = 20, Ly = 25,
// sawtooth walls, jenkins-richman), a closure's stripe averages with independent Gaussian errors
// of known size, and the Kolmogorov-Smirnov check of p-values.
#pragma once
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "coupling/compare/theory_stripes.hpp"
#include "coupling/runs/run_data.hpp"

namespace granflux::synthetic_runs {

// extra: further TOML tables ([closure], [boundary], ...).
inline Scene fig2_scene(double alpha = 0.9, const std::string& extra = "") {
  return parse_scene(
      fmt::format("[system]\nN = 256\nLx = 20.0\nLy = 25.0\nalpha = {}\n[solver]\ntol = 1e-10\n{}",
                  alpha, extra),
      "synthetic");
}

// sigma_T = rel T, sigma_n = rel n, sigma_q = rel_q max|q|, per stripe; the values are drawn when
// rng is given (T, n, q of each stripe in turn), else exact.
inline Observed noisy_stripes(const TheoryStripes& t, const StripeGrid& g, const Scene& s,
                              double rel, double rel_q, std::mt19937_64* rng) {
  std::normal_distribution<double> gauss;
  auto draw = [&]() { return rng ? gauss(*rng) : 0.0; };
  Observed o;
  o.grid = g;
  double qmax = 0;
  for (double q : t.q) qmax = std::max(qmax, std::abs(q));
  for (int k = 0; k < g.size(); ++k) {
    o.f.push_back(g.accessible_fraction(k, s.x_left(), s.x_right()));
    const double eT = rel * t.T[k], en = rel * t.n[k], eq = rel_q * qmax;
    o.T.push_back(t.T[k] + eT * draw()), o.T_err.push_back(eT);
    o.n.push_back(t.n[k] + en * draw()), o.n_err.push_back(en);
    o.q.push_back(t.q[k] + eq * draw()), o.q_err.push_back(eq);
  }
  o.T0 = t.T0, o.P = t.P;
  return o;
}

// Kolmogorov-Smirnov p-value of values against the uniform distribution (asymptotic series).
inline double ks_uniform_p(std::vector<double> u) {
  std::sort(u.begin(), u.end());
  const double n = static_cast<double>(u.size());
  double d = 0;
  for (size_t i = 0; i < u.size(); ++i) d = std::max({d, (i + 1) / n - u[i], u[i] - i / n});
  const double t = (std::sqrt(n) + 0.12 + 0.11 / std::sqrt(n)) * d;
  double p = 0;
  for (int k = 1; k < 100; ++k) p += 2 * std::pow(-1, k - 1) * std::exp(-2.0 * k * k * t * t);
  return std::clamp(p, 0.0, 1.0);
}

}  // namespace granflux::synthetic_runs
