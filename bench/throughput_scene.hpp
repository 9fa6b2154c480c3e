// The scene of the engine benchmarks (bench_engine_throughput, bench_engine_instructions): phi0 =
// 0.4, alpha = 0.9 between sawtooth walls (v_drive = eps), or elastic in a periodic box; the box
// keeps the Fig. 2 width Lx = 20 and grows in y with N (25.1 at N = 256).
#pragma once
#include "particles/engine.hpp"

namespace granflux {

inline EngineConfig throughput_scene(long N, bool periodic) {
  EngineConfig c;
  c.N = N;
  c.Lx = 20.0;
  c.Ly = static_cast<double>(N) * 3.141592653589793 / (4 * 0.4) / c.Lx;
  // A periodic box has no energy input: it is run elastic (alpha = 1) to stay stationary.
  c.alpha = periodic ? 1.0 : 0.9;
  c.periodic_x = periodic;
  c.left = c.right = {WallLawKind::Sawtooth, 1 - 0.81, 0.0};
  c.temperature = 0.005;
  c.tc = 1e-6;
  c.seed = 11;
  return c;
}

}  // namespace granflux
