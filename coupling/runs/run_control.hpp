// The measurement side of a SimulationRun (its two .cpp files share it): warm-up (given or
// detected), then observers attached and one block per sample interval, optionally until a target
// accuracy.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/block_average.hpp"
#include "coupling/runs/checkpoint.hpp"
#include "coupling/runs/simulation_run.hpp"
#include "particles/measurement.hpp"
#include "particles/warmup.hpp"

namespace granflux {

struct SimulationRun::Control {
  std::unique_ptr<Measurement> m;
  DriftTest drift;
  bool measuring = false;
  double warmup_end = 0, last_kinetic_integral = 0, last_time = 0;
  WarmupInfo info;
  BlockEstimate target;
  bool target_reached = false;
  std::vector<std::string> warnings;
};

}  // namespace granflux
