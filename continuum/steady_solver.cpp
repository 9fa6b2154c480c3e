// Direct solve, then continuation in alpha (theta from 0 to 1, alpha(theta) linear from 0.995) with
// adaptive steps: a step that fails is halved, one that succeeds grows by 1.5.
#include "continuum/steady_solver.hpp"

#include <fmt/format.h>

#include <chrono>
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

}  // namespace

SolveReport solve_steady(const Scene& scene, const SolveOptions& opt) {
  if (opt.method != "global" && opt.method != "shooting")
    throw InputError(fmt::format("--method {}: not a method (allowed: global, shooting)", opt.method));
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  SolveReport direct = solve_once(scene, opt, opt.warm);
  const bool unreachable = direct.error.rfind("no steady state", 0) == 0;
  if (direct.converged || !opt.continuation || unreachable) {
    direct.solver_seconds = elapsed();
    return direct;
  }
  // Continuation from the warm start's alpha if there is one (a scan's previous point), otherwise
  // from a near-elastic, nearly flat profile.
  const double alpha_easy = 0.995;
  const bool from_warm = opt.warm && !opt.warm->empty() && std::isfinite(opt.warm->alpha) &&
                         opt.warm->alpha != scene.alpha;
  if (!from_warm && scene.alpha >= alpha_easy) {
    direct.solver_seconds = elapsed();
    return direct;
  }
  const double alpha_start = from_warm ? opt.warm->alpha : alpha_easy;
  SolveReport last;
  if (from_warm) {
    last.converged = true;
    last.guess = *opt.warm;
  } else {
    last = solve_once(with_alpha(scene, alpha_easy), opt, nullptr);
  }
  int newton = direct.newton_iterations + last.newton_iterations;
  if (!last.converged) {
    direct.error += fmt::format("; continuation could not start at alpha = {}: {}", alpha_easy, last.error);
    direct.solver_seconds = elapsed();
    return direct;
  }
  double theta = 0.0, step = 0.25;
  int steps = 0;
  while (theta < 1.0) {
    const double next = std::min(1.0, theta + step);
    const double a = alpha_start + next * (scene.alpha - alpha_start);
    SolveReport r = solve_once(with_alpha(scene, a), opt, &last.guess);
    newton += r.newton_iterations;
    ++steps;
    if (r.converged) {
      theta = next;
      last = std::move(r);
      step *= 1.5;
    } else {
      step *= 0.5;
      // A density reaching close packing is the physics of the path, not a step too long: stop early.
      const bool physical = r.error.find("close packing") != std::string::npos;
      if (step < (physical ? 1.0 / 64 : 1.0 / 1024)) {
        last.converged = false;
        last.profiles = Profiles{};
        last.guess = Guess{};
        last.error = fmt::format("continuation in alpha stalled at alpha = {:.6g} (target {}): {}", a, scene.alpha,
                                 r.error);
        break;
      }
    }
  }
  last.newton_iterations = newton;
  last.continuation_steps = steps;
  last.solver_seconds = elapsed();
  return last;
}

}  // namespace granflux
