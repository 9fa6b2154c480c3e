// Multiple shooting: unknowns Y_k at segment starts xi_k = k/K; conditions g_L(Y_0) = 0,
// Y_k(xi_{k+1}) - Y_{k+1} = 0, g_R(Y_{K-1}(1)) = 0; Jacobian blocks from the variational equations.
#include "continuum/shooting_solver.hpp"

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "continuum/banded_newton.hpp"

namespace granflux {

namespace {

constexpr int kDim = 4 + 16;  // state and the 4x4 propagator, column-major

class SegmentIntegrator {
 public:
  SegmentIntegrator(const EnergyBalance& model, double rtol) : model_(model) {
    SUNContext_Create(nullptr, &ctx_);
    v_ = N_VNew_Serial(kDim, ctx_);
    N_VConst(0.0, v_);
    mem_ = CVodeCreate(CV_ADAMS, ctx_);
    CVodeInit(mem_, &SegmentIntegrator::rhs, 0.0, v_);
    CVodeSetUserData(mem_, this);
    CVodeSStolerances(mem_, rtol, rtol);
    nls_ = SUNNonlinSol_FixedPoint(v_, 0, ctx_);
    CVodeSetNonlinearSolver(mem_, nls_);
    CVodeSetMaxNumSteps(mem_, 200000);
    CVodeSetErrHandlerFn(
        mem_, [](int, const char*, const char*, char*, void*) {}, nullptr);
  }
  ~SegmentIntegrator() {
    CVodeFree(&mem_);
    SUNNonlinSolFree(nls_);
    N_VDestroy(v_);
    SUNContext_Free(&ctx_);
  }
  SegmentIntegrator(const SegmentIntegrator&) = delete;
  SegmentIntegrator& operator=(const SegmentIntegrator&) = delete;

  // Integrates from a to b. If outputs is given, also records the state at those xi in (a, b].
  bool integrate(double a, double b, const Vec4& y0, Vec4& yb, Mat4& Phi,
                 const std::vector<double>* out_xi = nullptr, std::vector<Vec4>* out_y = nullptr) {
    double* d = N_VGetArrayPointer(v_);
    Eigen::Map<Vec4>{d} = y0;
    Eigen::Map<Mat4>(d + 4) = Mat4::Identity();
    status_ = PointStatus::Ok;
    CVodeReInit(mem_, a, v_);
    CVodeSetStopTime(mem_, b);
    double t = a;
    if (out_xi) {
      for (double xo : *out_xi) {
        if (xo <= a || xo > b) continue;
        if (CVode(mem_, xo, v_, &t, CV_NORMAL) < 0) return false;
        out_y->push_back(Eigen::Map<const Vec4>(N_VGetArrayPointer(v_)));
      }
    }
    if (t < b && CVode(mem_, b, v_, &t, CV_NORMAL) < 0) return false;
    yb = Eigen::Map<const Vec4>(d);
    Phi = Eigen::Map<const Mat4>(d + 4);
    return yb.allFinite() && Phi.allFinite();
  }
  PointStatus status() const { return status_; }
  const Vec4& bad_state() const { return bad_; }
  double bad_xi() const { return bad_xi_; }

 private:
  static int rhs(double t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<SegmentIntegrator*>(data);
    const double* u = N_VGetArrayPointer(y);
    double* du = N_VGetArrayPointer(ydot);
    Vec4 f;
    Mat4 J;
    Eigen::Map<const Vec4> Y(u);
    PointStatus st = self->model_.rhs(Y, f, &J);
    if (st != PointStatus::Ok) {
      self->status_ = st;
      self->bad_ = Y;
      self->bad_xi_ = t;
      return 1;
    }
    Eigen::Map<Vec4>{du} = f;
    Eigen::Map<Mat4>(du + 4) = J * Eigen::Map<const Mat4>(u + 4);
    return 0;
  }
  const EnergyBalance& model_;
  SUNContext ctx_ = nullptr;
  N_Vector v_ = nullptr;
  void* mem_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  PointStatus status_ = PointStatus::Ok;
  Vec4 bad_ = Vec4::Zero();
  double bad_xi_ = 0.0;
};

struct ShootResult {
  bool ok = false;
  std::string error;
  int iterations = 0;
};

ShootResult shoot(const EnergyBalance& model, int K, double rtol, std::vector<Vec4>& Y,
                  int max_newton) {
  SegmentIntegrator integ(model, rtol);
  const int n = 4 * K;
  std::vector<Vec4> Yend(K);
  std::vector<Mat4> Phi(K);
  Mat24 JbL, JbR;
  std::string failure;
  BandedSystem sys;
  sys.size = n;
  sys.upper = 5;
  sys.lower = 5;
  sys.residual = [&](const double* u, double* F) -> int {
    auto Yk = [&](int k) { return Vec4(Eigen::Map<const Vec4>(u + 4 * k)); };
    Vec2 g;
    if (PointStatus st = model.bc(false, Yk(0), g, &JbL); st != PointStatus::Ok) {
      failure = model.describe(st, 0.0, Yk(0));
      return 1;
    }
    F[0] = g[0];
    F[1] = g[1];
    for (int k = 0; k < K; ++k) {
      if (!integ.integrate(static_cast<double>(k) / K, static_cast<double>(k + 1) / K, Yk(k),
                           Yend[k], Phi[k])) {
        failure = integ.status() != PointStatus::Ok
                      ? model.describe(integ.status(), integ.bad_xi(), integ.bad_state())
                      : fmt::format("CVODE failed on segment {} of {}", k + 1, K);
        return 1;
      }
      if (k + 1 < K) Eigen::Map<Vec4>(F + 2 + 4 * k) = Yend[k] - Yk(k + 1);
    }
    if (PointStatus st = model.bc(true, Yend[K - 1], g, &JbR); st != PointStatus::Ok) {
      failure = model.describe(st, 1.0, Yend[K - 1]);
      return 1;
    }
    F[n - 2] = g[0];
    F[n - 1] = g[1];
    return 0;
  };
  sys.jacobian = [&](const double*, BandWriter& set) -> int {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 2; ++r) set.add(r, c, JbL(r, c));
    const Mat24 JR = JbR * Phi[K - 1];
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 2; ++r) set.add(n - 2 + r, 4 * (K - 1) + c, JR(r, c));
    for (int k = 0; k + 1 < K; ++k)
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) set.add(2 + 4 * k + r, 4 * k + c, Phi[k](r, c));
        set.add(2 + 4 * k + r, 4 * (k + 1) + r, -1.0);
      }
    return 0;
  };
  std::vector<double> u(n);
  for (int k = 0; k < K; ++k) Eigen::Map<Vec4>(u.data() + 4 * k) = Y[k];
  NewtonResult nr = solve_banded(sys, u, std::max(1e-13, 0.1 * rtol), max_newton);
  if (nr.initial_point_inadmissible) return {false, "initial guess inadmissible: " + failure, 0};
  if (!nr.converged)
    return {
        false,
        fmt::format(
            "Newton stalled with |F| = {:.3g} after {} iterations with {} shooting segments ({}){}",
            nr.fnorm, nr.iterations, K, nr.flag,
            failure.empty() ? "" : "; last inadmissible point: " + failure),
        nr.iterations};
  for (int k = 0; k < K; ++k) Y[k] = Eigen::Map<const Vec4>(u.data() + 4 * k);
  return {true, "", nr.iterations};
}

// Dense output of a converged shooting solution on a uniform grid.
bool sample(const EnergyBalance& model, int K, double rtol, const std::vector<Vec4>& Y,
            const std::vector<double>& xo, std::vector<Vec4>& yo) {
  SegmentIntegrator integ(model, rtol);
  yo.clear();
  yo.push_back(Y[0]);
  for (int k = 0; k < K; ++k) {
    Vec4 yb;
    Mat4 Phi;
    if (!integ.integrate(static_cast<double>(k) / K, static_cast<double>(k + 1) / K, Y[k], yb, Phi,
                         &xo, &yo))
      return false;
  }
  return yo.size() == xo.size();
}

std::vector<Vec4> starts(const EnergyBalance& model, int K, const Guess* warm) {
  std::vector<double> xs(K);
  for (int k = 0; k < K; ++k) xs[k] = static_cast<double>(k) / K;
  return warm && !warm->empty() ? model.from_guess(*warm, xs) : model.initial_guess(xs);
}

}  // namespace

SolveReport solve_shooting(const EnergyBalance& model, const SolverSpec& opt, const Guess* warm) {
  constexpr int kOutputPoints = 201;
  const auto t0 = std::chrono::steady_clock::now();
  SolveReport rep;
  rep.method = SolverMethod::Shooting;
  auto finish = [&](const std::string& err, SolveCause cause = SolveCause::NotConverged) {
    rep.error = err;
    rep.converged = err.empty();
    rep.cause = rep.converged ? SolveCause::None : cause;
    rep.solver_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rep;
  };
  const double rtol = 0.05 * opt.tol;
  int K = opt.segments > 0 ? opt.segments : 16;
  std::vector<Vec4> Y;
  ShootResult sr;
  for (;;) {
    Y = starts(model, K, warm);
    sr = shoot(model, K, rtol, Y, opt.max_newton);
    rep.newton_iterations += sr.iterations;
    if (sr.ok || opt.segments > 0 || K >= 256) break;
    K *= 2;
  }
  rep.segments = K;
  if (!sr.ok) return finish(sr.error);

  std::vector<double> xo(kOutputPoints);
  for (int i = 0; i < kOutputPoints; ++i) xo[i] = static_cast<double>(i) / (kOutputPoints - 1);
  std::vector<Vec4> coarse, fine;
  if (!sample(model, K, rtol, Y, xo, coarse))
    return finish("CVODE failed while sampling the solution");
  // Re-solve at a 16x tighter integration tolerance: the difference estimates the coarser solve's
  // error, which bounds the finer one's. Tighten until that bound meets the tolerance.
  double r = rtol;
  for (int round = 0;; ++round) {
    r /= 16.0;
    std::vector<Vec4> Y2 = Y;
    ShootResult s2 = shoot(model, K, r, Y2, opt.max_newton);
    rep.newton_iterations += s2.iterations;
    if (!s2.ok) return finish("refined shooting solve failed: " + s2.error);
    if (!sample(model, K, r, Y2, xo, fine))
      return finish("CVODE failed while sampling the solution");
    rep.error_estimate = compare_solutions(model, coarse, fine);
    // CVODE controls the whole state, not each field: a small difference in one component (P is a
    // single number) can be a cancellation, so every field is given the largest difference.
    const double bound = rep.error_estimate.max();
    rep.error_estimate = ErrorEstimate{bound, bound, bound, bound};
    Y = std::move(Y2);
    if (rep.error_estimate.max() <= opt.tol || round == 3 || r < 1e-14) break;
    coarse = fine;
  }
  rep.guess = model.to_guess(xo, fine);
  rep.pressure = model.P_ref() * fine[0][3];
  if (rep.error_estimate.max() > opt.tol)
    return finish(
        fmt::format("shooting error estimate {:.2e} exceeds tol {:.1e} at CVODE rtol {:.1e}",
                    rep.error_estimate.max(), opt.tol, r));
  const SolveFailure bad = fill_profiles(model, xo, fine, rep.profiles);
  return finish(bad.message, bad.cause);
}

}  // namespace granflux
