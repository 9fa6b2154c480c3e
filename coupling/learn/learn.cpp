// Learning a closure from runs (see learn.hpp).
#include "coupling/learn/learn.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "continuum/closure_registry.hpp"
#include "core/choices.hpp"
#include "core/error.hpp"
#include "core/units.hpp"

namespace granflux {

namespace {

enum Function { kPstar, kZeta, kTransport };

std::unique_ptr<Closure> base_closure(const std::string& base, const Scene& scene) {
  ClosureParams p;
  p.alpha = scene.alpha, p.chi = scene.closure.chi;
  p.spec.name = base, p.spec.chi = scene.closure.chi;
  return make_closure(p);
}

// The rows of one function for one run (learn_fit.hpp), from its mean and leave-one-out states.
FunctionRows function_rows(const LearnRun& run, const Closure& base, Function fn) {
  FunctionRows r;
  r.K = static_cast<int>(run.mean.size()), r.G = run.groups(), r.alpha = run.scene.alpha;
  r.m = fn == kTransport ? 2 : 1;
  for (int row = 0; row <= r.G; ++row)
    for (const StripeState& s : row == 0 ? run.mean : run.loo[row - 1]) {
      const double phi = area_fraction(s.n);
      const Transport<double> t = base.transport(s.n, s.T);
      double y = 0;
      if (fn == kPstar) {
        y = s.p / (s.n * s.T * base.eos().pstar(phi)) - 1;
        r.f.push_back(1.0);
      } else if (fn == kZeta) {
        y = s.zeta / t.zeta - 1;
        r.f.push_back(1.0);
      } else {
        y = s.q + t.kappa() * s.dT + t.mu * s.dn;
        r.f.push_back(-t.kappa() * s.dT), r.f.push_back(-t.mu * s.dn);
      }
      if (!std::isfinite(y) || !(phi > 0) || !(phi < 1))
        throw InputError(fmt::format(
            "{}: the stripe at x = {:.4g} gives a non-finite {} residual (n = {:.6g}, T = {:.6g})",
            run.path, s.x,
            fn == kPstar  ? "p*"
            : fn == kZeta ? "zeta"
                          : "heat flux",
            s.n, s.T));
      r.y.push_back(y), r.phi.push_back(phi);
    }
  return r;
}

// The model with function `fn` set from basis b and fit f (coefficients split per factor).
void set_function(LearntModel& m, Function fn, const Basis& b, const LinearFit& f) {
  auto put = [&](LearntFunction& lf, int block, bool on) {
    lf.degree_phi = on ? b.degree_phi : -1, lf.degree_alpha = on ? b.degree_alpha : 0;
    const int S = on ? b.size() : 0;
    lf.c.assign(S, 0.0), lf.covariance.assign(S * S, 0.0);
    for (int i = 0; i < S; ++i) {
      lf.c[i] = f.c(block * b.size() + i);
      for (int j = 0; j < S; ++j)
        lf.covariance[i * S + j] = f.covariance(block * b.size() + i, block * b.size() + j);
    }
  };
  if (fn == kPstar) put(m.pstar, 0, b.size() > 0);
  if (fn == kZeta) put(m.zeta, 0, b.size() > 0);
  if (fn == kTransport) {
    put(m.kappa, 0, b.size() > 0), put(m.mu, 1, b.size() > 0 && b.factors[1]);
    m.kappa_mu_covariance.assign(m.kappa.size() * m.mu.size(), 0.0);
    for (size_t i = 0; i < m.kappa.size(); ++i)
      for (size_t j = 0; j < m.mu.size(); ++j)
        m.kappa_mu_covariance[i * m.mu.size() + j] = f.covariance(i, b.size() + j);
  }
}

// The largest |correlation| between the kappa and mu corrections f_kappa(phi, alpha) and
// f_mu(phi, alpha) over a 9 x alphas grid of the learnt range, and where it is.
double kappa_mu_correlation(const LearntModel& m, const std::vector<double>& alphas, double* at_phi,
                            double* at_alpha) {
  const size_t K = m.kappa.size(), M = m.mu.size();
  double worst = 0;
  for (double a : alphas)
    for (int i = 0; i <= 8; ++i) {
      const double phi = m.phi_lo + (m.phi_hi - m.phi_lo) * i / 8.0;
      const std::vector<double> bk = m.basis(m.kappa, phi, a), bm = m.basis(m.mu, phi, a);
      double vk = 0, vm = 0, ckm = 0;
      for (size_t r = 0; r < K; ++r)
        for (size_t c = 0; c < K; ++c) vk += bk[r] * m.kappa.covariance[r * K + c] * bk[c];
      for (size_t r = 0; r < M; ++r)
        for (size_t c = 0; c < M; ++c) vm += bm[r] * m.mu.covariance[r * M + c] * bm[c];
      for (size_t r = 0; r < K; ++r)
        for (size_t c = 0; c < M; ++c) ckm += bk[r] * m.kappa_mu_covariance[r * M + c] * bm[c];
      const double corr = vk > 0 && vm > 0 ? std::abs(ckm) / std::sqrt(vk * vm) : 0;
      if (corr > worst) worst = corr, *at_phi = phi, *at_alpha = a;
    }
  return worst;
}

// Why a correction cannot be used: 1 + f must stay positive on the learnt range, p* must keep the
// pressure rising with density, at every alpha learnt from, and with --mu auto a learnt mu must be
// told apart from kappa ("" when it can).
std::string invalid(const LearntModel& m, Function fn, const std::vector<double>& alphas,
                    ChiKind chi, const LearnOptions& o) {
  if (fn == kTransport && o.mu == "auto" && m.mu.size() > 0) {
    double phi = 0, alpha = 0;
    const double r = kappa_mu_correlation(m, alphas, &phi, &alpha);
    if (r > kMaxKappaMuCorrelation)
      return fmt::format(
          "kappa and mu not separately identifiable (their corrections correlate at {:.3f} at phi "
          "= {:.3g}, alpha = {:g}; above {:g})",
          r, phi, alpha, kMaxKappaMuCorrelation);
  }
  const LearntFunction& lf = fn == kPstar ? m.pstar : fn == kZeta ? m.zeta : m.kappa;
  for (double a : alphas) {
    for (int i = 0; i <= 200; ++i) {
      const double phi = m.phi_lo + (m.phi_hi - m.phi_lo) * i / 200.0;
      if (!(1 + m.value(lf, phi, a) > 0.05))
        return fmt::format("1 + f of {} falls below 0.05 at phi = {:.3g}, alpha = {:g}", lf.name,
                           phi, a);
    }
    // Past the range f levels off monotonically (phi_correction.hpp): its limits bound it there.
    const PhiCorrection pc = m.at(lf, a);
    const double span = m.phi_hi - m.phi_lo;
    for (double far : {m.phi_lo - 100 * span, m.phi_hi + 100 * span})
      if (pc.active() && !(1 + pc.eval(far) > 0.05))
        return fmt::format("1 + f of {} levels off below 0.05 past phi = {:.3g}, alpha = {:g}",
                           lf.name, far < m.phi_lo ? m.phi_lo : m.phi_hi, a);
    if (fn == kPstar) {
      EquationOfState eos(a, chi);
      eos.correct_pstar(m.at(m.pstar, a));
      if (!eos.monotone())
        return fmt::format("p* makes the pressure fall with density at alpha = {:g}", a);
    }
  }
  return "";
}

std::vector<Basis> candidates(const LearnOptions& o, const Basis& range, Function fn, int alphas,
                              bool mu_learnable) {
  std::vector<Basis> out;
  std::vector<std::vector<bool>> factor_sets = {{true}};
  if (fn == kTransport) {
    factor_sets.clear();
    if (o.mu != "base" && mu_learnable) factor_sets.push_back({true, true});
    if (o.mu != "learnt" || !mu_learnable) factor_sets.push_back({true, false});
  }
  Basis none = range;  // no correction: the same for every factor set, so tried once
  none.factors = factor_sets.back(), none.degree_phi = -1, none.degree_alpha = 0;
  out.push_back(none);
  for (const auto& fs : factor_sets) {
    Basis b = range;
    b.factors = fs;
    for (int dp = 0; dp <= o.max_degree_phi; ++dp)
      for (int da = 0; da <= std::min(o.max_degree_alpha, alphas - 1); ++da) {
        b.degree_phi = dp, b.degree_alpha = da;
        out.push_back(b);
      }
  }
  return out;
}

}  // namespace

LearnResult learn_closure(const std::vector<LearnRun>& given, const LearnOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  if (given.size() < 2)
    throw InputError(fmt::format("learn: {} run given; cross-validation over runs needs at least 2",
                                 given.size()));
  if (!(o.max_anisotropy > 0))
    throw InputError(fmt::format("--max-anisotropy {}: must be > 0", o.max_anisotropy));
  if (o.base == "constant" || is_learnt(o.base))
    throw InputError(
        fmt::format("--base {}: must be a built-in closure (garzo-dufty, ...)", o.base));
  if (o.mu != "auto" && o.mu != "learnt" && o.mu != "base")
    throw InputError(fmt::format("--mu {}: allowed are auto, learnt, base", o.mu));
  if (o.max_degree_phi < 0 || o.max_degree_phi > 8)
    throw InputError(fmt::format("--max-degree-phi {}: allowed 0..8", o.max_degree_phi));
  if (o.max_degree_alpha < 0 || o.max_degree_alpha > 4)
    throw InputError(fmt::format("--max-degree-alpha {}: allowed 0..4", o.max_degree_alpha));
  if (!(o.prior_width > 0) || !std::isfinite(o.prior_width))
    throw InputError(fmt::format("--prior-width {}: must be > 0", o.prior_width));
  LearnResult res;
  res.options = o;
  std::vector<LearnRun> runs;
  for (const LearnRun& r : given)
    if (r.mean.empty())
      res.skipped.push_back(r.path + ": " + r.skipped);
    else
      runs.push_back(r);
  if (runs.size() < 2)
    throw InputError(
        fmt::format("learn: {} of {} runs have 3 or more bulk stripes with |T_xx/T_yy - 1| <= {:g} "
                    "(--max-anisotropy); cross-validation over runs needs at least 2",
                    runs.size(), given.size(), o.max_anisotropy));
  LearntModel& m = res.model;
  m.base = o.base, m.chi = to_string(runs[0].scene.closure.chi);
  std::set<std::string> seen;
  std::vector<double> alphas;
  std::vector<std::array<FunctionRows, 3>> rows;
  bool mu_learnable = false;
  for (const LearnRun& r : runs) {
    if (!seen.insert(r.fingerprint).second)
      throw InputError(
          fmt::format("learn: {} is the same run as an earlier one (same scene and "
                      "seed): each run must be independent",
                      r.path));
    if (r.scene.closure.chi != runs[0].scene.closure.chi)
      throw InputError(fmt::format("{}: closure.chi differs from the first run's", r.path));
    const auto base = base_closure(o.base, r.scene);
    rows.push_back({function_rows(r, *base, kPstar), function_rows(r, *base, kZeta),
                    function_rows(r, *base, kTransport)});
    for (size_t i = 1; i < rows.back()[kTransport].f.size(); i += 2)
      mu_learnable |= rows.back()[kTransport].f[i] != 0;
    alphas.push_back(r.scene.alpha);
    m.run_paths.push_back(r.path), m.run_fingerprints.push_back(r.fingerprint);
  }
  m.phi_lo = 1, m.phi_hi = 0;
  for (const auto& rr : rows)
    for (int k = 0; k < rr[0].K; ++k)
      m.phi_lo = std::min(m.phi_lo, rr[0].phi[k]), m.phi_hi = std::max(m.phi_hi, rr[0].phi[k]);
  m.alpha_lo = *std::min_element(alphas.begin(), alphas.end());
  m.alpha_hi = *std::max_element(alphas.begin(), alphas.end());
  std::vector<double> distinct = alphas;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  Basis range;
  range.phi_lo = m.phi_lo, range.phi_hi = m.phi_hi, range.alpha_lo = m.alpha_lo,
  range.alpha_hi = m.alpha_hi;
  const char* names[] = {"pstar", "zeta", "transport"};
  for (Function fn : {kPstar, kZeta, kTransport}) {
    LearntReport rep;
    rep.name = names[fn];
    std::vector<size_t> use;  // runs with this function defined (zeta vanishes at alpha = 1)
    for (size_t i = 0; i < runs.size(); ++i)
      if (fn != kZeta || runs[i].scene.alpha < 1) use.push_back(i);
    rep.runs = static_cast<int>(use.size());
    int points = 0;
    for (size_t i : use) points += rows[i][fn].K;
    std::vector<std::pair<double, size_t>> order;
    for (const Basis& b :
         candidates(o, range, fn, static_cast<int>(distinct.size()), mu_learnable)) {
      if (b.parameters() > points / 4) continue;
      std::vector<LinearRun> lin;
      for (size_t i : use) lin.push_back(linear_run(rows[i][fn], b));
      rep.candidates.push_back(use.size() >= 2 ? cross_validate(lin, b, o.prior_width)
                                               : CrossValidation{b, 0, points});
      order.push_back({rep.candidates.back().chi2, rep.candidates.size() - 1});
    }
    std::sort(order.begin(), order.end());
    bool mu_unidentifiable = false;  // a better-predicting mu-learning basis was refused for it
    for (const auto& [cv, idx] : order) {
      const Basis& b = rep.candidates[idx].basis;
      std::vector<LinearRun> lin;
      for (size_t i : use) lin.push_back(linear_run(rows[i][fn], b));
      std::vector<const LinearRun*> all;
      for (const auto& l : lin) all.push_back(&l);
      const LinearFit f = fit_linear(all, o.prior_width);
      LearntModel trial = m;
      set_function(trial, fn, b, f);
      const std::string bad = invalid(trial, fn, distinct, runs[0].scene.closure.chi, o);
      if (!bad.empty()) {
        rep.why += (rep.why.empty() ? "" : "; ") + fmt::format("degree ({}, {}) passed over: {}",
                                                               b.degree_phi, b.degree_alpha, bad);
        mu_unidentifiable |= bad.rfind("kappa and mu not separately identifiable", 0) == 0;
        continue;
      }
      m = trial;
      rep.chosen = static_cast<int>(idx), rep.points = f.points, rep.parameters = f.parameters,
      rep.chi2 = f.chi2, rep.errors_in_variables = f.corrected;
      break;
    }
    if (rep.chosen < 0)
      throw ComputeError(fmt::format("learn: no usable correction of {} ({})", rep.name, rep.why));
    if (fn == kTransport) {
      const Basis& b = rep.candidates[rep.chosen].basis;
      double best_other = -1;
      for (const auto& c : rep.candidates)
        if (c.basis.factors != b.factors && (best_other < 0 || c.chi2 < best_other))
          best_other = c.chi2;
      const std::string with =
          best_other < 0 ? ""
                         : fmt::format(" (held-out chi2 {:.1f} against {:.1f} with mu {})",
                                       rep.candidates[rep.chosen].chi2, best_other,
                                       b.factors[1] ? "kept at the base's" : "learnt too");
      if (m.mu.size() > 0)
        m.mu_from = "learnt" + with;
      else if (!mu_learnable)
        m.mu_from = o.base + "'s (its mu vanishes: no correction can be learnt)";
      else if (o.mu == "base")
        m.mu_from = o.base + "'s (--mu base)";
      else if (mu_unidentifiable && best_other >= 0 && best_other < rep.candidates[rep.chosen].chi2)
        m.mu_from = o.base + "'s: learnt together with kappa it predicts held-out runs better" +
                    with + ", but kappa and mu are not separately identifiable from these runs " +
                    "(the learnt kappa is an effective conductivity)";
      else if (best_other >= 0 && best_other < rep.candidates[rep.chosen].chi2)
        m.mu_from = o.base + "'s: the bases learning mu that predict held-out runs better" + with +
                    " were passed over (see the note)";
      else
        m.mu_from = o.base + "'s: learning mu as well does not predict held-out runs better" + with;
    }
    res.reports.push_back(rep);
  }
  res.curves = reduced_curves(m, distinct);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

LearnResult learn_closure(const std::vector<std::string>& paths, const LearnOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<LearnRun> runs;
  for (const auto& p : paths)
    runs.push_back(learn_run(load_run(p), o.wall_layer, o.groups, o.max_anisotropy));
  LearnResult res = learn_closure(runs, o);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace granflux
