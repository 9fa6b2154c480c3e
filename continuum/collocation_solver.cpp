// Lobatto IIIA collocation: y_m = (y_i + y_{i+1})/2 - h/8 (f_{i+1} - f_i),
// R_i = y_{i+1} - y_i - h/6 (f_i + 4 f_m + f_{i+1}) = 0, plus two wall conditions at each end.
#include "continuum/collocation_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "continuum/banded_newton.hpp"

namespace granflux {

namespace {

struct MeshResult {
  bool ok = false;
  std::string error;
  int iterations = 0;
};

// Newton on a fixed mesh; y holds the guess on entry and the solution on success.
MeshResult newton_on_mesh(const EnergyBalance& model, const std::vector<double>& xi, std::vector<Vec4>& y,
                          int max_newton) {
  const int M = static_cast<int>(xi.size()) - 1;
  const int n = 4 * (M + 1);
  std::vector<Vec4> f(M + 1), fm(M);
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
    for (int i = 0; i < M; ++i) {
      const double h = xi[i + 1] - xi[i];
      Vec4 ym = 0.5 * (Y(i) + Y(i + 1)) - h / 8.0 * (f[i + 1] - f[i]);
      PointStatus st = model.rhs(ym, fm[i], &Jm[i]);
      if (st != PointStatus::Ok) {
        failure = model.describe(st, 0.5 * (xi[i] + xi[i + 1]), ym);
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
  sys.jacobian = [&](const double* u, const std::function<void(int, int, double)>& set) -> int {
    if (last_u.size() != static_cast<size_t>(n) || std::memcmp(last_u.data(), u, n * sizeof(double)) != 0) {
      std::vector<double> tmp(n);
      if (sys.residual(u, tmp.data()) != 0) return 1;
    }
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 2; ++r) {
        set(r, c, JbL(r, c));
        set(n - 2 + r, 4 * M + c, JbR(r, c));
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
          set(row + r, 4 * i + c, A(r, c));
          set(row + r, 4 * (i + 1) + c, B(r, c));
        }
    }
    return 0;
  };

  std::vector<double> u(n);
  for (int i = 0; i <= M; ++i) Eigen::Map<Vec4>(u.data() + 4 * i) = y[i];
  {
    std::vector<double> F(n);
    if (sys.residual(u.data(), F.data()) != 0) return {false, "initial guess inadmissible: " + failure, 0};
  }
  NewtonResult nr = solve_banded(sys, u, 1e-12, max_newton);
  MeshResult res;
  res.iterations = nr.iterations;
  if (!nr.converged) {
    res.error = fmt::format("Newton stalled with |F| = {:.3g} after {} iterations on {} intervals ({}){}", nr.fnorm,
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

}  // namespace

SolveReport solve_collocation(const EnergyBalance& model, const CollocationOptions& opt, const Guess* warm) {
  const auto t0 = std::chrono::steady_clock::now();
  SolveReport rep;
  rep.method = "global";
  std::vector<double> xi;
  std::vector<Vec4> y;
  if (warm && !warm->empty()) {
    // A warm start's mesh is the fine half of its two-mesh pair: start from its coarse half so that
    // repeated warm starts (continuation, scans) do not double the mesh each time.
    for (size_t i = 0; i < warm->xi.size(); i += 2) xi.push_back(warm->xi[i]);
    if (xi.back() != 1.0) xi.push_back(1.0);
    if (static_cast<int>(xi.size()) - 1 < opt.initial_intervals) xi = warm->xi;
    y = model.from_guess(*warm, xi);
  } else {
    for (int i = 0; i <= opt.initial_intervals; ++i) xi.push_back(static_cast<double>(i) / opt.initial_intervals);
    y = model.initial_guess(xi);
  }
  auto finish = [&](const std::string& err) {
    rep.error = err;
    rep.converged = err.empty();
    rep.solver_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rep;
  };

  MeshResult mr = newton_on_mesh(model, xi, y, opt.max_newton);
  rep.newton_iterations += mr.iterations;
  if (!mr.ok) return finish(mr.error);

  const double safety = 0.5;
  double prev_diff = 0.0;
  for (;;) {
    // The coarse collocation interpolant at the fine nodes: the nodes themselves and, at each
    // interval midpoint, y_m = (y_i + y_{i+1})/2 - h/8 (f_{i+1} - f_i). It is both the fine solve's
    // starting point and the coarse solution the fine one is compared with.
    const int M = static_cast<int>(xi.size()) - 1;
    std::vector<double> xf = bisect(xi);
    std::vector<Vec4> f(M + 1), coarse_at_fine(xf.size());
    for (int i = 0; i <= M; ++i) {
      model.rhs(y[i], f[i], nullptr);
      coarse_at_fine[2 * i] = y[i];
    }
    for (int i = 0; i < M; ++i)
      coarse_at_fine[2 * i + 1] = 0.5 * (y[i] + y[i + 1]) - (xi[i + 1] - xi[i]) / 8.0 * (f[i + 1] - f[i]);
    std::vector<Vec4> yf = coarse_at_fine;
    MeshResult fr = newton_on_mesh(model, xf, yf, opt.max_newton);
    rep.newton_iterations += fr.iterations;
    if (!fr.ok) return finish(fr.error);

    double qmax = 1e-300;
    for (const auto& v : yf) qmax = std::max(qmax, std::abs(v[1]));
    std::vector<double> local(M);
    for (int i = 0; i < M; ++i)
      local[i] = std::max({diff_norm(coarse_at_fine[2 * i + 1], yf[2 * i + 1], qmax), diff_norm(y[i], yf[2 * i], qmax),
                           diff_norm(y[i + 1], yf[2 * i + 2], qmax)});
    // Richardson for a 4th-order method, error(h/2) ~ |y_h - y_{h/2}| / 15, is trusted only once the
    // differences of two successive levels have shrunk like h^4 (ratio >= 8); before that the raw
    // difference is the estimate, so a profile that is not yet resolved is never under-reported.
    ErrorEstimate e = compare_solutions(model, coarse_at_fine, yf);
    const double diff = e.max();
    const double factor = (prev_diff > 0.0 && prev_diff / diff >= 8.0) ? 1.0 / 15.0 : 1.0;
    prev_diff = diff;
    e.T *= factor;
    e.n *= factor;
    e.q *= factor;
    e.P *= factor;
    rep.error_estimate = e;
    rep.intervals = static_cast<int>(xf.size()) - 1;
    if (e.max() <= opt.tol) {
      rep.guess = model.to_guess(xf, yf);
      std::string bad = fill_profiles(model, xf, yf, rep.profiles);
      rep.pressure = model.P_ref() * yf[0][3];
      return finish(bad);
    }
    const double target = (factor < 1.0 ? 15.0 : 1.0) * safety * opt.tol;
    std::vector<double> next;
    for (int i = 0; i < M; ++i) {
      int k = local[i] > target ? static_cast<int>(std::ceil(std::pow(local[i] / target, 0.25))) : 1;
      k = std::clamp(k, 1, 16);
      for (int j = 0; j < k; ++j) next.push_back(xi[i] + (xi[i + 1] - xi[i]) * j / k);
    }
    next.push_back(1.0);
    if (next.size() == xi.size()) next = xf;  // no interval flagged: refine uniformly
    if (2 * (static_cast<int>(next.size()) - 1) > opt.max_intervals)
      return finish(fmt::format("mesh limit: {} intervals needed for tol {:.1e}, solver.max_intervals = {} "
                                "(estimated error reached {:.2e})",
                                2 * (next.size() - 1), opt.tol, opt.max_intervals, e.max()));
    y = model.from_guess(model.to_guess(xf, yf), next);
    xi = std::move(next);
    ++rep.refinements;
    MeshResult rr = newton_on_mesh(model, xi, y, opt.max_newton);
    rep.newton_iterations += rr.iterations;
    if (!rr.ok) return finish(rr.error);
  }
}

}  // namespace granflux
