// The inverse problem (docs/design.md §5): the driving velocity v_drive (the same on both sawtooth
// walls) for which the continuum solution has a target mean temperature T0 or pressure P. Secant
// iteration on log Q(log v), started from the scaling Q ~ v^2 that the exact-flux problem obeys,
// warm-started solves.
#pragma once
#include <string>

#include "continuum/steady_solver.hpp"
#include "core/result_record.hpp"

namespace granflux {

struct DriveDesign {
  std::string quantity;  // T0 | P
  double target = 0, achieved = 0, v_drive = 0;
  int solves = 0;
  double seconds = 0;
  Scene scene;                  // with the designed drive
  ResultRecord record() const;  // `design --json`
};

DriveDesign design_drive(const Scene& scene, const std::string& quantity, double target);
// target_spec: "T0=VALUE" or "P=VALUE" (as `design --target`).
DriveDesign design_drive(const Scene& scene, const std::string& target_spec);

}  // namespace granflux
