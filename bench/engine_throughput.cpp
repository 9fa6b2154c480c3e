// Collisions per second of the event-driven engine on one core (no measurement attached): N = 256,
// 4096, 65536 at phi0 = 0.4, alpha = 0.9, between sawtooth walls (v_drive = eps), and in an elastic periodic box;
// then what each optional effect costs (TC, a thermal wall, a short diagnostics interval).
// The box keeps the Fig. 2 width Lx = 20 and grows in y, so that every N simulates the same state (a
// box grown in both directions changes the physics: long boxes cluster) and the scaling is the engine's.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <memory>
#include <vector>
#include <algorithm>

#include "particles/engine.hpp"
#include "particles/measurement.hpp"

using namespace granflux;

namespace {
EngineConfig scene(long N, bool periodic) {
  EngineConfig c;
  c.N = N;
  c.Lx = 20.0;
  c.Ly = N * 3.141592653589793 / (4 * 0.4) / c.Lx;  // 25.1 at N = 256: the Fig. 2 box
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

// One engine per N, warmed up for 100 collisions per disk (heat crosses the box), then timed in
// interleaved rounds, so that all N see the same machine; best and median of the rounds.
void scaling(bool periodic) {
  const long sizes[] = {256, 4096, 65536};
  constexpr int kRounds = 5;
  std::vector<std::unique_ptr<Engine>> engines;
  for (long N : sizes) {
    engines.push_back(std::make_unique<Engine>(scene(N, periodic)));
    engines.back()->run(std::numeric_limits<double>::infinity(), 100 * N);
  }
  std::vector<std::vector<double>> ns(engines.size());
  std::vector<double> events(engines.size()), stale(engines.size());
  for (int round = 0; round < kRounds; ++round)
    for (size_t k = 0; k < engines.size(); ++k) {
      Engine& e = *engines[k];
      const long start = e.totals().collisions, ev0 = e.totals().events, st0 = e.totals().stale_events;
      const long collisions = std::max(1000000L, 20 * sizes[k]);
      const std::clock_t t0 = std::clock();
      e.run(std::numeric_limits<double>::infinity(), start + collisions);
      const double sec = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
      const double n = static_cast<double>(e.totals().collisions - start);
      ns[k].push_back(1e9 * sec / n);
      events[k] += static_cast<double>(e.totals().events - ev0) / n / kRounds;
      stale[k] += static_cast<double>(e.totals().stale_events - st0) / n / kRounds;
    }
  double base_best = 0, base_median = 0;
  for (size_t k = 0; k < engines.size(); ++k) {
    std::sort(ns[k].begin(), ns[k].end());
    const double best = ns[k].front(), median = ns[k][kRounds / 2];
    if (k == 0) base_best = best, base_median = median;
    fmt::print("{:<10} {:>6} {:>10.3e} {:>10.3e} {:>9.1f} {:>9.1f} {:>7.2f}x {:>7.2f}x {:>8.2f} {:>6.3f} {:>6.0f}\n",
               periodic ? "periodic" : "sawtooth", sizes[k], 1e9 / best, 1e9 / median, best, best / events[k],
               best / base_best, median / base_median, events[k], stale[k],
               static_cast<double>(engines[k]->memory_bytes()) / sizes[k]);
    std::fflush(stdout);
  }
}

int main() {
  fmt::print("{:<10} {:>6} {:>10} {:>10} {:>9} {:>9} {:>8} {:>8} {:>8} {:>6} {:>6}\n", "boundary", "N", "coll/s",
             "coll/s", "ns/coll", "ns/event", "cost", "cost", "events", "stale", "bytes");
  fmt::print("{:<10} {:>6} {:>10} {:>10} {:>9} {:>9} {:>8} {:>8} {:>8} {:>6} {:>6}\n", "", "", "best", "median",
             "best", "best", "best", "median", "/coll", "/coll", "/disk");
  scaling(false);
  scaling(true);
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
