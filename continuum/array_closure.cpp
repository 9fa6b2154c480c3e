// ArrayClosure (see array_closure.hpp).
#include "continuum/array_closure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"

namespace granflux {

namespace {
// Central differences: truncation h^2 f''' against rounding eps/h, balanced at h = eps^(1/3).
constexpr double kStep = 6.0e-6;
constexpr int kMaxNewton = 100;
constexpr size_t kMaxCached = 1 << 18;
}  // namespace

size_t ArrayClosure::KeyHash::operator()(const std::pair<double, double>& k) const {
  const auto a = std::bit_cast<uint64_t>(k.first), b = std::bit_cast<uint64_t>(k.second);
  return static_cast<size_t>(a * 0x9E3779B97F4A7C15ull ^
                             (b + 0x632BE59BD9B4E019ull + (a << 6) + (a >> 2)));
}

ArrayClosure::ArrayClosure(const ClosureParams& p, ArrayClosureFunctions f)
    : GenericClosure(p, p.alpha), f_(std::move(f)) {
  for (const auto* fn : {&f_.kappa, &f_.mu, &f_.zeta, &f_.pressure})
    if (!*fn)
      throw InputError(
          fmt::format("closure '{}': kappa, mu, zeta and pressure must all be given", f_.name));
}

std::string ArrayClosure::status() const {
  return "user-defined (array functions); derivatives by central differences";
}

std::vector<double> ArrayClosure::call(const ArrayFunction& f, const std::vector<double>& n,
                                       const std::vector<double>& T) const {
  std::vector<double> out(n.size(), std::nan(""));
  f(n, T, out);
  if (out.size() != n.size())
    throw InputError(fmt::format("closure '{}': a function returned {} values for {} points",
                                 f_.name, out.size(), n.size()));
  return out;
}

double ArrayClosure::density_limit() const {
  return number_density(std::min(1.0, eos().phi_max()));
}

double ArrayClosure::pressure(double n, double T) const { return call(f_.pressure, {n}, {T})[0]; }

template <class S>
Transport<S> ArrayClosure::compute(const S& n, const S& T) const {
  if constexpr (std::is_same_v<S, double>) {
    const std::vector<double> nv{n}, Tv{T};
    Transport<double> t;
    t.kappa_kinetic = call(f_.kappa, nv, Tv)[0];
    t.kappa_collisional = 0.0;
    t.mu = call(f_.mu, nv, Tv)[0];
    t.zeta = call(f_.zeta, nv, Tv)[0];
    return t;
  } else {
    // Values at the centre and at n +- h n, T +- h T, in one call per function; derivatives by the
    // chain rule.
    const double n0 = n.value(), T0 = T.value(), hn = kStep * n0, hT = kStep * T0;
    const std::vector<double> nv{n0, n0 + hn, n0 - hn, n0, n0}, Tv{T0, T0, T0, T0 + hT, T0 - hT};
    auto lift = [&](const ArrayFunction& f) {
      const std::vector<double> v = call(f, nv, Tv);
      const double dn = (v[1] - v[2]) / (2 * hn), dT = (v[3] - v[4]) / (2 * hT);
      return AD(v[0], dn * n.derivatives() + dT * T.derivatives());
    };
    Transport<AD> t;
    t.kappa_kinetic = lift(f_.kappa);
    t.kappa_collisional = AD(0.0, Eigen::Vector2d::Zero());
    t.mu = lift(f_.mu);
    t.zeta = lift(f_.zeta);
    return t;
  }
}
template Transport<double> ArrayClosure::compute<double>(const double&, const double&) const;
template Transport<AD> ArrayClosure::compute<AD>(const AD&, const AD&) const;

void ArrayClosure::batch(const std::vector<double>& T, const std::vector<double>& P,
                         std::vector<ArrayState>& out) const {
  const size_t m = T.size();
  out.assign(m, ArrayState{});
  // 1. p(n, T) = P for every point at once: Newton with a finite-difference slope, kept inside the
  // bracket
  //    [lo, hi] (p increases with n) and bisecting when a step leaves it. The ideal-gas n = P/T
  //    starts it.
  const double n_limit = density_limit();
  std::vector<double> n(m), lo(m, 0.0), hi(m, n_limit);
  std::vector<char> active(m, 1), found(m, 0);
  for (size_t i = 0; i < m; ++i) n[i] = std::min(P[i] / T[i], 0.5 * n_limit);
  for (int it = 0; it < kMaxNewton; ++it) {
    std::vector<size_t> idx;
    for (size_t i = 0; i < m; ++i)
      if (active[i]) idx.push_back(i);
    if (idx.empty()) break;
    std::vector<double> nn, TT;
    for (size_t i : idx) {
      nn.push_back(n[i]);
      TT.push_back(T[i]);
    }
    for (size_t i : idx) {
      nn.push_back(n[i] * (1 + 1e-7));
      TT.push_back(T[i]);
    }
    const std::vector<double> p = call(f_.pressure, nn, TT);
    const size_t k = idx.size();
    for (size_t j = 0; j < k; ++j) {
      const size_t i = idx[j];
      const double r = p[j] - P[i];
      if (std::isfinite(r) && std::abs(r) <= 2e-15 * P[i]) {
        active[i] = 0;
        found[i] = 1;
        continue;
      }
      if (!std::isfinite(r) || r > 0)
        hi[i] = n[i];
      else
        lo[i] = n[i];
      const double slope = (p[j + k] - p[j]) / (n[i] * 1e-7);
      double next = n[i] - r / slope;
      if (!std::isfinite(next) || next <= lo[i] || next >= hi[i]) next = 0.5 * (lo[i] + hi[i]);
      if (hi[i] - lo[i] <= 1e-15 * hi[i]) {  // bracket closed: a root, or the limit reached
        active[i] = 0;
        found[i] = hi[i] < n_limit && std::isfinite(r) && std::abs(r) <= 1e-10 * P[i];
        n[i] = hi[i];
        continue;
      }
      n[i] = next;
    }
  }
  // 2. Transport at the roots and the four neighbours of (dn/dT)_P = -p_T / p_n, one call per
  // function.
  std::vector<double> rn, rT;
  std::vector<size_t> idx;
  for (size_t i = 0; i < m; ++i)
    if (found[i]) {
      idx.push_back(i);
      rn.push_back(n[i]);
      rT.push_back(T[i]);
    }
  if (idx.empty()) return;
  const size_t k = idx.size();
  std::vector<double> dn(4 * k), dT(4 * k);
  for (size_t j = 0; j < k; ++j) {
    const double a = rn[j], t = rT[j], ha = kStep * a, ht = kStep * t;
    const double pn[4] = {a + ha, a - ha, a, a}, pT[4] = {t, t, t + ht, t - ht};
    for (int c = 0; c < 4; ++c) {
      dn[c * k + j] = pn[c];
      dT[c * k + j] = pT[c];
    }
  }
  const std::vector<double> kap = call(f_.kappa, rn, rT), mu = call(f_.mu, rn, rT),
                            zeta = call(f_.zeta, rn, rT);
  const std::vector<double> pd = call(f_.pressure, dn, dT);
  const ClosureSpec& on = params().spec;  // the scene's term switches (kappa counts as kinetic)
  for (size_t j = 0; j < k; ++j) {
    ArrayState& s = out[idx[j]];
    const double p_n = (pd[j] - pd[k + j]) / (2 * kStep * rn[j]);
    const double p_T = (pd[2 * k + j] - pd[3 * k + j]) / (2 * kStep * rT[j]);
    s.n = rn[j];
    s.kappa = on.kappa_kinetic ? kap[j] : 0.0;
    s.mu = on.mu ? mu[j] : 0.0;
    s.zeta = on.zeta ? zeta[j] : 0.0;
    s.dn_dT = -p_T / p_n;
    s.ok = std::isfinite(s.kappa) && std::isfinite(s.mu) && std::isfinite(s.zeta) &&
           std::isfinite(s.dn_dT) && p_n > 0;
  }
}

void ArrayClosure::prefetch(const std::vector<double>& T, const std::vector<double>& P) const {
  std::vector<ArrayState> states;
  batch(T, P, states);
  std::lock_guard<std::mutex> lock(mutex_);
  if (cache_.size() + T.size() > kMaxCached) cache_.clear();
  for (size_t i = 0; i < T.size(); ++i) cache_[{T[i], P[i]}] = states[i];
}

ArrayState ArrayClosure::state(double T, double P) const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = cache_.find({T, P}); it != cache_.end()) return it->second;
  }
  prefetch({T}, {P});
  std::lock_guard<std::mutex> lock(mutex_);
  return cache_.at({T, P});
}

}  // namespace granflux
