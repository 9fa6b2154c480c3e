// Direct solve, then continuation in alpha (theta from 0 to 1, alpha(theta) linear from 0.995) with
// adaptive steps: a step that fails is halved, one that succeeds grows by 1.5.
#include "continuum/steady_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "continuum/closure_registry.hpp"
#include "continuum/collocation_solver.hpp"
#include "continuum/shooting_solver.hpp"
#include "core/error.hpp"
#include "core/scene_edit.hpp"

namespace granflux {

Scene with_alpha(const Scene& scene, double alpha) { return edited(scene, "system.alpha", alpha); }

namespace {

SolveReport solve_once(const Scene& scene, const Guess* warm) {
  auto closure = make_closure(scene);
  SolveReport rep;
  rep.method = scene.solver.method;
  try {
    EnergyBalance model(scene, *closure);
    if (scene.solver.method == SolverMethod::Shooting)
      return solve_shooting(model, scene.solver, warm);
    return solve_collocation(model, scene.solver, warm);
  } catch (const SolveError& e) {
    rep.error = e.what();
    rep.cause = e.cause();
    return rep;
  } catch (const ComputeError& e) {
    rep.error = e.what();
    rep.cause = SolveCause::NotConverged;
    return rep;
  }
}

// Follows scene_at(theta) from theta = 0, where `last` solves it, to theta = 1 with adaptive steps:
// a failed step is halved, a successful one grows by 1.5. value_at names the parameter in messages.
SolveReport follow(const std::function<Scene(double)>& scene_at,
                   const std::function<double(double)>& value_at, const char* what,
                   SolveReport last, int& newton, int& steps) {
  double theta = 0.0, step = 0.25;
  while (theta < 1.0) {
    const double next = std::min(1.0, theta + step);
    SolveReport r = solve_once(scene_at(next), &last.guess);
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
    const bool physical = r.cause == SolveCause::ClosePacking;
    if (step < (physical ? 1.0 / 64 : 1.0 / 1024)) {
      last.converged = false;
      last.profiles = Profiles{};
      last.guess = Guess{};
      last.cause = r.cause;
      last.error = fmt::format("continuation in {} stalled at {} = {:.6g} (target {:.6g}): {}",
                               what, what, value_at(next), value_at(1.0), r.error);
      break;
    }
  }
  return last;
}

// nested: a solve inside the continuation in lambda, which must not start another one.
SolveReport solve_from(const Scene& scene, const Guess* warm, bool nested) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  auto done = [&](SolveReport r, int newton, int steps) {
    r.newton_iterations = newton;
    r.continuation_steps = steps;
    r.solver_seconds = elapsed();
    return r;
  };
  SolveReport direct = solve_once(scene, warm);
  int newton = direct.newton_iterations, steps = 0;
  const bool unreachable = direct.cause == SolveCause::NoSteadyState;
  if (direct.converged || !scene.solver.continuation || unreachable)
    return done(direct, newton, steps);

  // 1. Continuation in alpha: from the warm start's alpha if there is one (a scan's previous
  // point),
  //    otherwise from a near-elastic, nearly flat profile.
  // A learnt closure is refused beyond the alpha range it was learnt on.
  const double alpha_easy = std::min(0.995, largest_alpha(scene.closure));
  const bool from_warm =
      warm && !warm->empty() && std::isfinite(warm->alpha) && warm->alpha != scene.alpha;
  std::string reason = direct.error;
  if (from_warm || scene.alpha < alpha_easy) {
    const double a0 = from_warm ? warm->alpha : alpha_easy;
    SolveReport start;
    if (from_warm) {
      start.converged = true;
      start.guess = *warm;
    } else {
      start = solve_once(with_alpha(scene, alpha_easy), nullptr);
      newton += start.newton_iterations;
    }
    if (start.converged) {
      SolveReport r = follow(
          [&](double t) { return with_alpha(scene, a0 + t * (scene.alpha - a0)); },
          [&](double t) { return a0 + t * (scene.alpha - a0); }, "alpha", start, newton, steps);
      if (r.converged || r.cause == SolveCause::ClosePacking) return done(r, newton, steps);
      reason = r.error;
      direct.cause = r.cause;
    } else {
      reason += fmt::format("; continuation in alpha could not start at alpha = {}: {}", alpha_easy,
                            start.error);
    }
  }

  // 2. Continuation in the line density lambda = N/Ly (through Ly, so lambda varies continuously),
  //    from a dilute, weakly inhomogeneous system, with alpha continuation allowed at its start.
  const double lambda = scene.line_density(), lambda_easy = 8.0;
  if (lambda > 2.0 * lambda_easy && !nested) {
    auto scene_at = [&](double t) {
      return edited(scene, {{"system.Lx", scene.Lx, ""},
                            {"system.Ly", scene.Ly * std::pow(lambda / lambda_easy, 1.0 - t), ""}});
    };
    SolveReport start = solve_from(scene_at(0.0), nullptr, true);
    newton += start.newton_iterations;
    steps += start.continuation_steps;
    if (start.converged) {
      SolveReport r = follow(
          scene_at, [&](double t) { return std::pow(lambda_easy, 1 - t) * std::pow(lambda, t); },
          "lambda", start, newton, steps);
      return done(r, newton, steps);
    }
    reason += fmt::format("; continuation in lambda could not start at lambda = {}: {}",
                          lambda_easy, start.error);
  }
  direct.error = reason;
  return done(direct, newton, steps);
}

}  // namespace

SolveReport solve_steady(const Scene& scene, const Guess* warm) {
  return solve_from(scene, warm, false);
}

}  // namespace granflux
