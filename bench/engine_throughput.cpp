// Collisions per second of the event-driven engine on one core (no measurement attached): N = 256,
// 4096, 65536 at phi0 = 0.4, alpha = 0.9, between sawtooth walls (v_drive = eps), and in an elastic periodic box;
// then what each optional effect costs (TC, a thermal wall, a short diagnostics interval).
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>

#include "particles/engine.hpp"
#include "particles/measurement.hpp"

using namespace granflux;

namespace {
EngineConfig scene(long N, bool periodic) {
  EngineConfig c;
  c.N = N;
  c.Ly = std::sqrt(N * 3.141592653589793 / (4 * 0.4) * 25.0 / 20.0);  // Lx : Ly = 20 : 25 as in Fig. 2
  c.Lx = c.Ly * 20.0 / 25.0;
  // A periodic box has no energy input: it is run elastic (alpha = 1) to stay stationary.
  c.alpha = periodic ? 1.0 : 0.9;
  c.periodic_x = periodic;
  c.left = c.right = {WallLawKind::Sawtooth, 1 - 0.81, 0.0};
  c.temperature = 0.005;
  c.tc = 1e-6;
  c.seed = 11;
  return c;
}
struct Result {
  double rate, ns_per_collision, bytes_per_particle;
};
enum class Observe { None, Paper, All };
// Warm up, then time `collisions` more, optionally in chunks of `interval` mean free times (one
// measurement block each when observing).
Result measure(const EngineConfig& c, long collisions, double interval = 0.0, Observe obs = Observe::None) {
  Engine e(c);
  e.run(std::numeric_limits<double>::infinity(), 20 * c.N);
  MeasurementConfig mc;
  mc.N = c.N, mc.Lx = c.Lx, mc.Ly = c.Ly, mc.periodic = c.periodic_x;
  mc.stripes = static_cast<int>(std::lround(c.Lx));
  mc.flight = mc.collisional = obs != Observe::None;
  if (obs == Observe::All) mc.histogram_stripes = {0, mc.stripes / 2, mc.stripes - 1};
  Measurement m(mc);
  if (obs != Observe::None) {
    m.start(e);
    e.set_observer(&m);
  }
  const long start = e.totals().collisions;
  const std::clock_t t0 = std::clock();
  if (interval > 0) {
    while (e.totals().collisions < start + collisions) {
      e.run(e.time() + interval * e.mean_free_time(), start + collisions);
      if (obs != Observe::None) m.end_block(e);
    }
  } else {
    e.run(std::numeric_limits<double>::infinity(), start + collisions);
  }
  const double sec = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
  const double n = static_cast<double>(e.totals().collisions - start);
  return {n / sec, 1e9 * sec / n, static_cast<double>(e.memory_bytes()) / c.N};
}
}  // namespace

int main() {
  fmt::print("{:<10} {:>8} {:>16} {:>14} {:>14}\n", "boundary", "N", "collisions/s", "ns/collision", "bytes/particle");
  for (bool periodic : {false, true}) {
    double base = 0;
    for (long N : {256L, 4096L, 65536L}) {
      Result r = measure(scene(N, periodic), std::max(2000000L, 40 * N));
      if (N == 256) base = r.ns_per_collision;
      fmt::print("{:<10} {:>8} {:>16.3e} {:>14.1f} {:>14.0f}   ({:.2f}x the N = 256 cost)\n",
                 periodic ? "periodic" : "sawtooth", N, r.rate, r.ns_per_collision, r.bytes_per_particle,
                 r.ns_per_collision / base);
      std::fflush(stdout);
    }
  }
  // Optional effects at N = 4096 between sawtooth walls, measured in one run each, same seed.
  const long N = 4096, n = 4000000;
  EngineConfig off = scene(N, false);
  off.tc = 0.0;
  EngineConfig on = scene(N, false);
  EngineConfig thermal = scene(N, false);
  thermal.right = {WallLawKind::Thermal, 0.0, 0.01};
  const Result r_off = measure(off, n), r_on = measure(on, n), r_th = measure(thermal, n);
  const Result r_d1 = measure(on, n, 1.0), r_d100 = measure(on, n, 100.0);
  fmt::print("\nN = {} sawtooth, {} collisions each:\n", N, n);
  fmt::print("  TC off                       {:8.1f} ns/collision\n", r_off.ns_per_collision);
  fmt::print("  TC on                        {:8.1f} ns/collision ({:+.1f} %)\n", r_on.ns_per_collision,
             100 * (r_on.ns_per_collision / r_off.ns_per_collision - 1));
  fmt::print("  thermal right wall (TC on)   {:8.1f} ns/collision ({:+.1f} % vs sawtooth)\n", r_th.ns_per_collision,
             100 * (r_th.ns_per_collision / r_on.ns_per_collision - 1));
  fmt::print("  diagnostics every 100 tau    {:8.1f} ns/collision ({:+.1f} %)\n", r_d100.ns_per_collision,
             100 * (r_d100.ns_per_collision / r_on.ns_per_collision - 1));
  fmt::print("  diagnostics every 1 tau      {:8.1f} ns/collision ({:+.1f} %)\n", r_d1.ns_per_collision,
             100 * (r_d1.ns_per_collision / r_on.ns_per_collision - 1));
  // Observers (N = 4096, sawtooth, TC on, blocks of 20 mean free times, stripes of width 1): none, the
  // paper's set (flight moments and collisional parts: n, T, q_kin, q_int, zeta, p_xx), and all (plus
  // velocity histograms in three stripes).
  const Result o_none = measure(on, n, 20.0), o_paper = measure(on, n, 20.0, Observe::Paper),
               o_all = measure(on, n, 20.0, Observe::All);
  fmt::print("\nobservers, N = {} sawtooth, blocks of 20 tau:\n", N);
  fmt::print("  none                         {:8.1f} ns/collision ({:.3g} collisions/s)\n", o_none.ns_per_collision,
             o_none.rate);
  fmt::print("  paper set                    {:8.1f} ns/collision ({:+.1f} %)\n", o_paper.ns_per_collision,
             100 * (o_paper.ns_per_collision / o_none.ns_per_collision - 1));
  fmt::print("  all, with histograms         {:8.1f} ns/collision ({:+.1f} %)\n", o_all.ns_per_collision,
             100 * (o_all.ns_per_collision / o_none.ns_per_collision - 1));
  return 0;
}
