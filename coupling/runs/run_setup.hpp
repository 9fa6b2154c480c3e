// From a scene to the particle side: the engine configuration (initial temperature from the paper's
// Eq. 1 when driven, automatic TC) and the observers its [measure] table lists.
#pragma once
#include "core/scene.hpp"

namespace granflux {

struct EngineConfig;
struct MeasurementConfig;

EngineConfig engine_config(const Scene& s, bool check);
MeasurementConfig measurement_config(const Scene& s);
// Same wall kinds and drives on both sides: profiles must then be (anti)symmetric.
bool symmetric_driving(const Scene& s);

}  // namespace granflux
