// Lobatto IIIA collocation: y_m = (y_i + y_{i+1})/2 - h/8 (f_{i+1} - f_i),
// R_i = y_{i+1} - y_i - h/6 (f_i + 4 f_m + f_{i+1}) = 0, plus two wall conditions at each end.
#include "continuum/collocation_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

#include "continuum/banded_newton.hpp"

namespace granflux {

namespace {

struct MeshResult {
  bool ok = false;
  std::string error;
  int iterations = 0;
};

// Newton on a fixed mesh; y holds the guess on entry and the solution on success.
MeshResult newton_on_mesh(const EnergyBalance& model, const std::vector<double>& xi,
                          std::vector<Vec4>& y, int max_newton) {
  const int M = static_cast<int>(xi.size()) - 1;
  const int n = 4 * (M + 1);
  std::vector<Vec4> f(M + 1), fm(M), ym(M), nodes;
  std::vector<Mat4> J(M + 1), Jm(M);
  Mat24 JbL, JbR;
  std::string failure;
  std::vector<double> last_u;

  BandedSystem sys;
  sys.size = n;
  sys.upper = 5;
  sys.lower = 5;
  sys.residual = [&](const double* u, double* F) -> int {
    auto Y = [&](int i) { return Eigen::Map<const Vec4>(u + 4 * i); };
    if (model.batched()) {  // a closure evaluated in batches is told the node states first
      nodes.resize(M + 1);
      for (int i = 0; i <= M; ++i) nodes[i] = Y(i);
      model.prefetch(nodes, true);
    }
    for (int i = 0; i <= M; ++i) {
      PointStatus st = model.rhs(Y(i), f[i], &J[i]);
      if (st != PointStatus::Ok) {
        failure = model.describe(st, xi[i], Y(i));
        return 1;
      }
    }
    Vec2 g;
    if (PointStatus st = model.bc(false, Y(0), g, &JbL); st != PointStatus::Ok) {
      failure = model.describe(st, 0.0, Y(0));
      return 1;
    }
    F[0] = g[0];
    F[1] = g[1];
    for (int i = 0; i < M; ++i)
      ym[i] = 0.5 * (Y(i) + Y(i + 1)) - (xi[i + 1] - xi[i]) / 8.0 * (f[i + 1] - f[i]);
    model.prefetch(ym, true);
    for (int i = 0; i < M; ++i) {
      const double h = xi[i + 1] - xi[i];
      PointStatus st = model.rhs(ym[i], fm[i], &Jm[i]);
      if (st != PointStatus::Ok) {
        failure = model.describe(st, 0.5 * (xi[i] + xi[i + 1]), ym[i]);
        return 1;
      }
      Eigen::Map<Vec4>(F + 2 + 4 * i) = Y(i + 1) - Y(i) - h / 6.0 * (f[i] + 4.0 * fm[i] + f[i + 1]);
    }
    if (PointStatus st = model.bc(true, Y(M), g, &JbR); st != PointStatus::Ok) {
      failure = model.describe(st, 1.0, Y(M));
      return 1;
    }
    F[n - 2] = g[0];
    F[n - 1] = g[1];
    last_u.assign(u, u + n);
    return 0;
  };
  sys.jacobian = [&](const double* u, BandWriter& set) -> int {
    if (last_u.size() != static_cast<size_t>(n) ||
        std::memcmp(last_u.data(), u, n * sizeof(double)) != 0) {
      std::vector<double> tmp(n);
      if (sys.residual(u, tmp.data()) != 0) return 1;
    }
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 2; ++r) {
        set.add(r, c, JbL(r, c));
        set.add(n - 2 + r, 4 * M + c, JbR(r, c));
      }
    }
    const Mat4 I = Mat4::Identity();
    for (int i = 0; i < M; ++i) {
      const double h = xi[i + 1] - xi[i];
      const Mat4 A = -I - h / 6.0 * (J[i] + 4.0 * Jm[i] * (0.5 * I + h / 8.0 * J[i]));
      const Mat4 B = I - h / 6.0 * (J[i + 1] + 4.0 * Jm[i] * (0.5 * I - h / 8.0 * J[i + 1]));
      const int row = 2 + 4 * i;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
          set.add(row + r, 4 * i + c, A(r, c));
          set.add(row + r, 4 * (i + 1) + c, B(r, c));
        }
    }
    return 0;
  };

  std::vector<double> u(n);
  for (int i = 0; i <= M; ++i) Eigen::Map<Vec4>(u.data() + 4 * i) = y[i];
  NewtonResult nr = solve_banded(sys, u, 1e-12, max_newton);
  if (nr.initial_point_inadmissible) return {false, "initial guess inadmissible: " + failure, 0};
  MeshResult res;
  res.iterations = nr.iterations;
  if (!nr.converged) {
    res.error = fmt::format(
        "Newton stalled with |F| = {:.3g} after {} iterations on {} intervals ({}){}", nr.fnorm,
        nr.iterations, M, nr.flag, failure.empty() ? "" : "; last inadmissible point: " + failure);
    return res;
  }
  for (int i = 0; i <= M; ++i) y[i] = Eigen::Map<const Vec4>(u.data() + 4 * i);
  res.ok = true;
  return res;
}

std::vector<double> bisect(const std::vector<double>& xi) {
  std::vector<double> out;
  out.reserve(2 * xi.size());
  for (size_t i = 0; i + 1 < xi.size(); ++i) {
    out.push_back(xi[i]);
    out.push_back(0.5 * (xi[i] + xi[i + 1]));
  }
  out.push_back(xi.back());
  return out;
}

// Scaled difference norm: ln T absolute, q relative to max |q|, m absolute, P relative.
double diff_norm(const Vec4& a, const Vec4& b, double qmax) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]) / qmax, std::abs(a[2] - b[2]),
                   std::abs(a[3] - b[3]) / std::abs(b[3])});
}

// The collocation interpolant of a solution on the bisected mesh: the nodes themselves and, at each
// interval midpoint, y_m = (y_i + y_{i+1})/2 - h/8 (f_{i+1} - f_i).
std::vector<Vec4> collocation_interpolant(const EnergyBalance& model, const std::vector<double>& xi,
                                          const std::vector<Vec4>& y) {
  const size_t M = xi.size() - 1;
  std::vector<Vec4> f(M + 1), out(2 * M + 1);
  model.prefetch(y, false);
  for (size_t i = 0; i <= M; ++i) {
    model.rhs(y[i], f[i], nullptr);
    out[2 * i] = y[i];
  }
  for (size_t i = 0; i < M; ++i)
    out[2 * i + 1] = 0.5 * (y[i] + y[i + 1]) - (xi[i + 1] - xi[i]) / 8.0 * (f[i + 1] - f[i]);
  return out;
}

// Per coarse interval: the largest scaled difference between the coarse interpolant and the fine
// solution at the interval's three fine nodes.
std::vector<double> local_deviation(const std::vector<Vec4>& coarse,
                                    const std::vector<Vec4>& fine) {
  double qmax = 1e-300;
  for (const auto& v : fine) qmax = std::max(qmax, std::abs(v[1]));
  std::vector<double> local((fine.size() - 1) / 2);
  for (size_t i = 0; i < local.size(); ++i)
    for (size_t k = 2 * i; k <= 2 * i + 2; ++k)
      local[i] = std::max(local[i], diff_norm(coarse[k], fine[k], qmax));
  return local;
}

}  // namespace

SolveReport solve_collocation(const EnergyBalance& model, const SolverSpec& opt,
                              const Guess* warm) {
  const auto t0 = std::chrono::steady_clock::now();
  SolveReport rep;
  rep.method = SolverMethod::Global;
  std::vector<double> xi;
  for (int i = 0; i <= opt.initial_intervals; ++i)
    xi.push_back(static_cast<double>(i) / opt.initial_intervals);
  auto finish = [&](const std::string& err, SolveCause cause = SolveCause::NotConverged) {
    rep.error = err;
    rep.converged = err.empty();
    rep.cause = rep.converged ? SolveCause::None : cause;
    rep.solver_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rep;
  };

  // A warm start brings its coarsest mesh (every fourth node of its finest), adapted to a
  // neighbouring problem, so a scan usually passes in one round of three meshes; if Newton fails
  // there, the coarse uniform mesh is tried with the warm values.
  std::vector<Vec4> y;
  MeshResult mr;
  if (warm && !warm->empty() && warm->xi.size() > 8) {
    std::vector<double> xw;
    for (size_t i = 0; i < warm->xi.size(); i += 4) xw.push_back(warm->xi[i]);
    if (xw.back() != 1.0) xw.push_back(1.0);
    y = model.from_guess(*warm, xw);
    mr = newton_on_mesh(model, xw, y, opt.max_newton);
    rep.newton_iterations += mr.iterations;
    if (mr.ok) xi = std::move(xw);
  }
  if (!mr.ok) {
    y = warm && !warm->empty() ? model.from_guess(*warm, xi) : model.initial_guess(xi);
    mr = newton_on_mesh(model, xi, y, opt.max_newton);
    rep.newton_iterations += mr.iterations;
  }
  if (!mr.ok) return finish(mr.error);

  // Three nested meshes A, B = A/2, C = B/2. The differences d1 = |y_A - y_B| and d2 = |y_B - y_C|
  // give the observed convergence ratio r = d1/d2 (16 for a 4th-order scheme, less where a closure
  // is only C1); the error of y_C is then 2 d2/(r - 1) (the geometric tail with a safety factor 2),
  // accepted only once r >= 2.
  double previous_estimate = std::numeric_limits<double>::infinity();
  for (int round = 0;; ++round) {
    std::vector<double> xb = bisect(xi), xc = bisect(xb);
    std::vector<Vec4> yb_start = collocation_interpolant(model, xi, y), yb = yb_start;
    MeshResult fb = newton_on_mesh(model, xb, yb, opt.max_newton);
    rep.newton_iterations += fb.iterations;
    if (!fb.ok) return finish(fb.error);
    std::vector<Vec4> yc_start = collocation_interpolant(model, xb, yb), yc = yc_start;
    MeshResult fc = newton_on_mesh(model, xc, yc, opt.max_newton);
    rep.newton_iterations += fc.iterations;
    if (!fc.ok) return finish(fc.error);

    const ErrorEstimate d1 = compare_solutions(model, yb_start, yb);
    const ErrorEstimate d2 = compare_solutions(model, yc_start, yc);
    // One ratio for all fields, from the max norms (a single number such as P can show a ratio that
    // is large by cancellation); the geometric tail assumes it constant, a safety factor 2 covers
    // drift.
    const double ratio = d2.max() > 0.0 ? std::min(d1.max() / d2.max(), 16.0) : 16.0;
    const bool asymptotic = ratio >= 2.0;
    const double tail = 2.0 / (std::max(ratio, 2.0) - 1.0);
    rep.error_estimate = {d2.T * tail, d2.n * tail, d2.q * tail, d2.P * tail};
    // P is fixed by the whole profile through the mass condition; its own mesh difference can be
    // small while its error is not (seen on the alpha = 0.6 divergent-chi case), so it gets the
    // largest.
    rep.error_estimate.P = rep.error_estimate.max();
    rep.intervals = static_cast<int>(xc.size()) - 1;
    if (asymptotic && rep.error_estimate.max() <= opt.tol) {
      rep.guess = model.to_guess(xc, yc);
      const SolveFailure bad = fill_profiles(model, xc, yc, rep.profiles);
      rep.pressure = model.P_ref() * yc[0][3];
      return finish(bad.message, bad.cause);
    }

    // New A by equidistribution: A interval j wants rho_j pieces so that, two bisections later, the
    // local error seen at level B (e_j, spacing h_j/2) falls to tol/4 at order p = log2(r), i.e.
    // rho_j = (e_j / (tol/4))^(1/p) / 2; the estimate, about twice that error, then meets tol with
    // margin. rho_j < 1 coarsens (at most 4x per round).
    const double p = asymptotic ? std::log2(ratio) : 1.0;
    std::vector<double> local = local_deviation(yc_start, yc);  // per B interval
    const int M = static_cast<int>(xi.size()) - 1;
    std::vector<double> cumulative(M + 1, 0.0);
    for (int j = 0; j < M; ++j) {
      const double e = std::max(local[2 * j], local[2 * j + 1]);
      const double rho = asymptotic ? 0.5 * std::pow(e / (0.25 * opt.tol), 1.0 / p) : 2.0;
      cumulative[j + 1] = cumulative[j] + std::clamp(rho, 0.25, 16.0);
    }
    const int pieces = std::max(8, static_cast<int>(std::ceil(cumulative[M])));
    std::vector<double> next = {0.0};
    for (int k = 1, j = 0; k < pieces; ++k) {
      const double c = cumulative[M] * k / pieces;
      while (cumulative[j + 1] < c) ++j;
      next.push_back(xi[j] + (xi[j + 1] - xi[j]) * (c - cumulative[j]) /
                                 (cumulative[j + 1] - cumulative[j]));
    }
    next.push_back(1.0);
    // Progress guard: a round that did not halve the estimate (noise floor, a kink) bisects
    // instead.
    if (rep.error_estimate.max() > 0.5 * previous_estimate && next.size() <= xb.size()) next = xb;
    previous_estimate = rep.error_estimate.max();
    if (round >= 40)
      return finish(fmt::format(
          "error estimate stalled at {:.2e} after {} mesh rounds (tol {:.1e}): round-off "
          "floor or an unresolved feature",
          rep.error_estimate.max(), round, opt.tol));
    if (4 * (static_cast<int>(next.size()) - 1) > opt.max_intervals)
      return finish(
          fmt::format("mesh limit: {} intervals needed for tol {:.1e}, solver.max_intervals = {} "
                      "(estimated error reached {:.2e})",
                      4 * (next.size() - 1), opt.tol, opt.max_intervals, rep.error_estimate.max()));
    y = model.from_guess(model.to_guess(xc, yc), next);
    xi = std::move(next);
    ++rep.refinements;
    MeshResult rr = newton_on_mesh(model, xi, y, opt.max_newton);
    rep.newton_iterations += rr.iterations;
    if (!rr.ok) return finish(rr.error);
  }
}

}  // namespace granflux
