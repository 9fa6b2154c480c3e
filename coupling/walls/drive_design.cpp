// Secant search for the drive (see drive_design.hpp).
#include "coupling/walls/drive_design.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "continuum/steady_solution.hpp"
#include "core/error.hpp"
#include "core/scene_edit.hpp"

namespace granflux {

DriveDesign design_drive(const Scene& scene, const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos)
    throw InputError(fmt::format("--target '{}': expected T0=VALUE or P=VALUE", spec));
  double value = 0;
  try {
    size_t used = 0;
    value = std::stod(spec.substr(eq + 1), &used);
    if (used != spec.size() - eq - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InputError(fmt::format("--target '{}': '{}' is not a number", spec, spec.substr(eq + 1)));
  }
  return design_drive(scene, spec.substr(0, eq), value);
}

DriveDesign design_drive(const Scene& scene, const std::string& quantity, double target) {
  if (quantity != "T0" && quantity != "P")
    throw InputError(fmt::format("--target {}=...: the quantity must be T0 or P", quantity));
  if (!(target > 0) || !std::isfinite(target))
    throw InputError(fmt::format("--target {}={}: must be a positive number", quantity, target));
  if (scene.left.kind != WallKind::Sawtooth || scene.right.kind != WallKind::Sawtooth ||
      scene.v_left() <= 0)
    throw InputError(
        "design: both walls must be sawtooth with v_drive > 0 (the drive is what is designed)");
  const auto t0 = std::chrono::steady_clock::now();
  DriveDesign d;
  d.quantity = quantity;
  d.target = target;
  Guess warm;
  auto evaluate = [&](double v) {
    const Scene s = edited(scene, {{"walls.left.v_drive", v, ""}, {"walls.right.v_drive", v, ""}});
    const SteadySolution sol = SteadySolution::solve(s, warm.empty() ? nullptr : &warm);
    ++d.solves;
    if (!sol.converged())
      throw ComputeError(
          fmt::format("design: no steady state at v_drive = {:.6g}: {}", v, sol.cause()));
    warm = sol.guess();
    d.scene = s;
    return quantity == "P" ? sol.pressure() : sol.mean_temperature();
  };
  double v0 = 0.5 * (scene.v_left() + scene.v_right()), q0 = evaluate(v0);
  double v1 = v0 * std::sqrt(target / q0), q1 = evaluate(v1);
  for (int it = 0; it < 30 && std::abs(q1 / target - 1) > 1e-9; ++it) {
    const double slope = (std::log(q1) - std::log(q0)) / (std::log(v1) - std::log(v0));
    const double v2 =
        std::exp(std::log(v1) + (std::log(target) - std::log(q1)) /
                                    (std::isfinite(slope) && slope != 0 ? slope : 2.0));
    v0 = v1, q0 = q1;
    v1 = v2, q1 = evaluate(v1);
  }
  if (std::abs(q1 / target - 1) > 1e-6)
    throw ComputeError(
        fmt::format("design: {} = {} not reached (closest {:.6g} at v_drive = {:.6g})", quantity,
                    target, q1, v1));
  d.v_drive = v1;
  d.achieved = q1;
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

ResultRecord DriveDesign::record() const {
  ResultRecord r;
  r.add("quantity", quantity, "", "quantity");
  r.add("target", target, "", "target");
  r.add("achieved", achieved, "", "achieved");
  r.add("v_drive", v_drive, "v0", "v_drive");
  r.add("solves", static_cast<long>(solves), "", "solves");
  r.add("seconds", seconds, "s", "time");
  return r;
}

}  // namespace granflux
