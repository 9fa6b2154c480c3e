// The engine under callgrind (engine_instructions.sh): a warm-up of 20 collisions per disk, then M
// collisions in measured(), the one function whose instructions and simulated cache misses are
// counted; an optional third argument 0 or 1 sets the look-ahead prefetch (else the engine's own
// choice). The sawtooth scene of bench_engine_throughput.
#include <fmt/format.h>

#include <cstdlib>
#include <limits>
#include <string>

#include "particles/engine.hpp"
#include "throughput_scene.hpp"

using namespace granflux;

__attribute__((noinline)) void measured(Engine& e, long collisions) {
  e.run(std::numeric_limits<double>::infinity(), e.totals().collisions + collisions);
}

int main(int argc, char** argv) {
  const auto number = [&](int k, const char* name) {
    char* end = nullptr;
    const long v = k < argc ? std::strtol(argv[k], &end, 10) : 0;
    if (k >= argc || *end != '\0' || v <= 0) {
      fmt::print(stderr,
                 "bench_engine_instructions: {} = '{}' is not allowed (a positive integer; usage: "
                 "bench_engine_instructions N COLLISIONS [LOOK_AHEAD 0|1])\n",
                 name, k < argc ? argv[k] : "");
      std::exit(2);
    }
    return v;
  };
  const long N = number(1, "N"), M = number(2, "COLLISIONS");
  const std::string look_ahead = argc > 3 ? argv[3] : "";
  if (argc > 4 || (argc > 3 && look_ahead != "0" && look_ahead != "1")) {
    fmt::print(stderr,
               "bench_engine_instructions: LOOK_AHEAD = '{}' is not allowed (0 or 1, and nothing "
               "after it)\n",
               argc > 4 ? argv[4] : look_ahead);
    return 2;
  }
  const EngineConfig c = throughput_scene(N, false);
  try {
    Engine e(c);
    if (!look_ahead.empty()) e.set_look_ahead(look_ahead == "1");
    e.run(std::numeric_limits<double>::infinity(), 20 * N);
    const long ev = e.totals().events;
    measured(e, M);
    fmt::print("collisions {} events {} bytes {} look_ahead {}\n", M, e.totals().events - ev,
               e.memory_bytes(), e.look_ahead() ? 1 : 0);
  } catch (const std::exception& ex) {
    fmt::print(stderr, "bench_engine_instructions: {}\n", ex.what());
    return 1;
  }
  return 0;
}
