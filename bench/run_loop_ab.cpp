// In-process A/B of the run loop: A drives an engine directly in sample intervals (engine.run and
// the time series, the least any loop does), B is SimulationRun::step on the same scene (run
// observers, measurement control, checkpoint cadence). Slices alternate A, B; the figure is the
// median over slices of B/A in CPU seconds per collision, at N = 256, 4096 and 65536 (benchmark
// scene, no measurement, sample interval 100 mean free times).
//   ./build/release/bench/bench_run_loop_ab [SLICES]
#include <fmt/format.h>

#include <algorithm>
#include <ctime>
#include <limits>
#include <string>
#include <vector>

#include "coupling/runs/run_setup.hpp"
#include "coupling/runs/simulation_file.hpp"
#include "coupling/runs/simulation_run.hpp"
#include "particles/engine.hpp"

using namespace granflux;

namespace {
double cpu() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  const int slices = argc > 1 ? std::max(3, std::atoi(argv[1])) : 15;
  fmt::print("{:>6} {:>12} {:>12} {:>8} {:>14}\n", "N", "A ns/coll", "B ns/coll", "B/A",
             "B/A min-max");
  for (long N : {256L, 4096L, 65536L}) {
    const double Ly = static_cast<double>(N) * 3.141592653589793 / (4 * 0.4) / 20.0;
    const Scene s =
        parse_scene(fmt::format("[system]\nN = {}\nLx = 20.0\nLy = {:.17g}\nalpha = 0.9\n"
                                "[simulation]\ncollisions = {}\n",
                                N, Ly, std::numeric_limits<long>::max()),
                    "bench");
    Engine a(engine_config(s, false));
    TimeSeries series;
    SimulationRun b(s);
    const double dt = 100.0 * a.mean_free_time();
    const int per_slice = N >= 65536  ? 1
                          : N >= 4096 ? 4
                                      : 40;  // sample intervals per slice, 0.3-2 s
    std::vector<double> ta, tb, q;
    for (int k = 0; k < slices; ++k) {
      const long ca = a.totals().collisions;
      double t0 = cpu();
      for (int i = 0; i < per_slice; ++i) {
        a.run(a.time() + dt, std::numeric_limits<long>::max());
        series.sample(a);
      }
      ta.push_back((cpu() - t0) / static_cast<double>(a.totals().collisions - ca));
      const long cb = b.engine().totals().collisions;
      t0 = cpu();
      for (int i = 0; i < per_slice; ++i) b.step();
      tb.push_back((cpu() - t0) / static_cast<double>(b.engine().totals().collisions - cb));
      q.push_back(tb.back() / ta.back());
    }
    fmt::print("{:>6} {:>12.1f} {:>12.1f} {:>8.3f} {:>7.3f}-{:.3f}\n", N, 1e9 * median(ta),
               1e9 * median(tb), median(q), *std::min_element(q.begin(), q.end()),
               *std::max_element(q.begin(), q.end()));
  }
  return 0;
}
