// Direct solve, then continuation in alpha (theta from 0 to 1, alpha(theta) linear from 0.995) with
// adaptive steps: a step that fails is halved, one that succeeds grows by 1.5.
#include "continuum/steady_solver.hpp"

#include <fmt/format.h>

#include <chrono>
#include <functional>
#include <cmath>

#include "continuum/closure_registry.hpp"
#include "continuum/collocation_solver.hpp"
#include "continuum/shooting_solver.hpp"
#include "core/error.hpp"

namespace granflux {

SolveOptions options_from(const Scene& s) {
  SolveOptions o;
  o.method = s.solver.method;
  o.tol = s.solver.tol;
  o.initial_intervals = s.solver.initial_intervals;
  o.max_intervals = s.solver.max_intervals;
  o.max_newton = s.solver.max_newton;
  o.segments = s.solver.segments;
  o.continuation = s.solver.continuation;
  return o;
}

Scene with_alpha(const Scene& scene, double alpha) {
  Scene s = scene;
  s.alpha = alpha;
  for (Wall* w : {&s.left, &s.right})
    if (w->kind == WallKind::Sawtooth && !w->v_drive_given) w->v_drive = s.epsilon();
  return s;
}

namespace {

SolveReport solve_once(const Scene& scene, const SolveOptions& opt, const Guess* warm) {
  auto closure = make_closure(scene);
  SolveReport rep;
  rep.method = opt.method;
  try {
    EnergyBalance model(scene, *closure);
    if (opt.method == "shooting") {
      ShootingOptions so;
      so.tol = opt.tol;
      so.segments = opt.segments;
      so.max_newton = opt.max_newton;
      return solve_shooting(model, so, warm);
    }
    CollocationOptions co;
    co.tol = opt.tol;
    co.initial_intervals = opt.initial_intervals;
    co.max_intervals = opt.max_intervals;
    co.max_newton = opt.max_newton;
    return solve_collocation(model, co, warm);
  } catch (const ComputeError& e) {
    rep.error = e.what();
    return rep;
  }
}

// Follows scene_at(theta) from theta = 0, where `last` solves it, to theta = 1 with adaptive steps: a
// failed step is halved, a successful one grows by 1.5. value_at names the parameter in messages.
SolveReport follow(const std::function<Scene(double)>& scene_at, const std::function<double(double)>& value_at,
                   const char* what, const SolveOptions& opt, SolveReport last, int& newton, int& steps) {
  double theta = 0.0, step = 0.25;
  while (theta < 1.0) {
    const double next = std::min(1.0, theta + step);
    SolveReport r = solve_once(scene_at(next), opt, &last.guess);
    newton += r.newton_iterations;
    ++steps;
    if (r.converged) {
      theta = next;
      last = std::move(r);
      step *= 1.5;
      continue;
    }
    step *= 0.5;
    // A density reaching close packing is the physics of the path, not a step too long: stop early.
    const bool physical = r.error.find("close packing") != std::string::npos;
    if (step < (physical ? 1.0 / 64 : 1.0 / 1024)) {
      last.converged = false;
      last.profiles = Profiles{};
      last.guess = Guess{};
      last.error = fmt::format("continuation in {} stalled at {} = {:.6g} (target {:.6g}): {}", what, what,
                               value_at(next), value_at(1.0), r.error);
      break;
    }
  }
  return last;
}

}  // namespace

SolveReport solve_steady(const Scene& scene, const SolveOptions& opt) {
  if (opt.method != "global" && opt.method != "shooting")
    throw InputError(fmt::format("--method {}: not a method (allowed: global, shooting)", opt.method));
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  auto done = [&](SolveReport r, int newton, int steps) {
    r.newton_iterations = newton;
    r.continuation_steps = steps;
    r.solver_seconds = elapsed();
    return r;
  };
  SolveReport direct = solve_once(scene, opt, opt.warm);
  int newton = direct.newton_iterations, steps = 0;
  const bool unreachable = direct.error.rfind("no steady state", 0) == 0;
  if (direct.converged || !opt.continuation || unreachable) return done(direct, newton, steps);

  // 1. Continuation in alpha: from the warm start's alpha if there is one (a scan's previous point),
  //    otherwise from a near-elastic, nearly flat profile.
  const double alpha_easy = 0.995;
  const bool from_warm =
      opt.warm && !opt.warm->empty() && std::isfinite(opt.warm->alpha) && opt.warm->alpha != scene.alpha;
  std::string reason = direct.error;
  if (from_warm || scene.alpha < alpha_easy) {
    const double a0 = from_warm ? opt.warm->alpha : alpha_easy;
    SolveReport start;
    if (from_warm) {
      start.converged = true;
      start.guess = *opt.warm;
    } else {
      start = solve_once(with_alpha(scene, alpha_easy), opt, nullptr);
      newton += start.newton_iterations;
    }
    if (start.converged) {
      SolveReport r = follow([&](double t) { return with_alpha(scene, a0 + t * (scene.alpha - a0)); },
                             [&](double t) { return a0 + t * (scene.alpha - a0); }, "alpha", opt, start, newton, steps);
      if (r.converged || r.error.find("close packing") != std::string::npos) return done(r, newton, steps);
      reason = r.error;
    } else {
      reason += fmt::format("; continuation in alpha could not start at alpha = {}: {}", alpha_easy, start.error);
    }
  }

  // 2. Continuation in the line density lambda = N/Ly (through Ly, so lambda varies continuously),
  //    from a dilute, weakly inhomogeneous system, with alpha continuation allowed at its start.
  const double lambda = scene.line_density(), lambda_easy = 8.0;
  if (lambda > 2.0 * lambda_easy && !opt.density_continuation_started) {
    auto scene_at = [&](double t) {
      Scene s = scene;
      s.Ly = scene.Ly * std::pow(lambda / lambda_easy, 1.0 - t);
      return s;
    };
    SolveOptions sub = opt;
    sub.warm = nullptr;
    sub.density_continuation_started = true;
    SolveReport start = solve_steady(scene_at(0.0), sub);
    newton += start.newton_iterations;
    steps += start.continuation_steps;
    if (start.converged) {
      SolveReport r = follow(scene_at, [&](double t) { return std::pow(lambda_easy, 1 - t) * std::pow(lambda, t); },
                             "lambda", opt, start, newton, steps);
      return done(r, newton, steps);
    }
    reason += fmt::format("; continuation in lambda could not start at lambda = {}: {}", lambda_easy, start.error);
  }
  direct.error = reason;
  return done(direct, newton, steps);
}

}  // namespace granflux
