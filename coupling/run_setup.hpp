// From a scene to the particle side: the engine configuration (initial temperature from the paper's
// Eq. 1 when driven, automatic TC) and the observers its [measure] table lists.
#pragma once
#include "core/scene.hpp"
#include "particles/engine.hpp"
#include "particles/measurement.hpp"

namespace granflux {

EngineConfig engine_config(const Scene& s, bool check);
MeasurementConfig measurement_config(const Scene& s);
// Same wall kinds and drives on both sides: profiles must then be (anti)symmetric.
bool symmetric_driving(const Scene& s);

// A run made in memory (tests, benchmarks): warm-up of `warmup` mean free times, then blocks of
// `block` mean free times until at least `blocks` blocks and `min_collisions` collisions.
struct RunData;
RunData simulate_in_memory(const Scene& s, double warmup, double block, int blocks, long min_collisions = 0);

}  // namespace granflux
