// Collisions per second of the event-driven engine on one core (no measurement attached): N = 256,
// 4096, 65536 at phi0 = 0.4, alpha = 0.9, between sawtooth walls (v_drive = eps), and in an elastic
// periodic box; then what each optional effect costs (TC, a thermal wall, a short diagnostics
// interval). The box (throughput_scene.hpp) keeps the Fig. 2 width Lx = 20 and grows in y, so that
// every N simulates the same state (a box grown in both directions changes the physics: long boxes
// cluster) and the scaling is the engine's. Then the cost from N = 4096 to 131072 beside the host's
// random-access latency over each engine's size. Last, the look-ahead prefetch and the calendar's
// deferred ring writes, each against none, at N = 65536, and with --large also at N = 524288 (100
// MB, memory-bound; the warm-up takes about a minute); and the AVX2 pair test against the scalar
// loop.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <limits>
#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include "particles/engine.hpp"
#include "particles/measurement.hpp"
#include "throughput_scene.hpp"

using namespace granflux;

namespace {
enum class Observe { None, Paper, All };
// One configuration, warmed up, timed chunk by chunk: `interval` > 0 runs in pieces of that many
// mean free times (a diagnostics sample, or a measurement block when observing).
struct Case {
  std::unique_ptr<Engine> e;
  std::unique_ptr<Measurement> m;
  double interval = 0.0;
  std::vector<double> ns;
  Case(const EngineConfig& c, double interval_, Observe obs)
      : e(std::make_unique<Engine>(c)), interval(interval_) {
    e->run(std::numeric_limits<double>::infinity(), 100 * c.N);
    if (obs == Observe::None) return;
    MeasurementConfig mc;
    mc.N = c.N, mc.Lx = c.Lx, mc.Ly = c.Ly, mc.periodic = c.periodic_x;
    mc.stripes = static_cast<int>(std::lround(c.Lx));
    mc.flight = mc.collisional = true;
    if (obs == Observe::All) mc.histogram_stripes = {0, mc.stripes / 2, mc.stripes - 1};
    m = std::make_unique<Measurement>(mc);
    m->start(*e);
    e->set_observer(m.get());
  }
  void chunk(long collisions) {
    const long stop = e->totals().collisions + collisions;
    const std::clock_t t0 = std::clock();
    if (interval > 0) {
      while (e->totals().collisions < stop) {
        e->run(e->time() + interval * e->mean_free_time(), stop);
        if (m) m->end_block(*e);
      }
    } else {
      e->run(std::numeric_limits<double>::infinity(), stop);
    }
    ns.push_back(1e9 * static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC /
                 static_cast<double>(collisions));
  }
  double median() {
    std::sort(ns.begin(), ns.end());
    return ns[ns.size() / 2];
  }
};
// Interleaved rounds over the cases, so that they all see the same machine; the median per case.
std::vector<double> medians(std::vector<Case>& cases, int rounds, long collisions) {
  for (int r = 0; r < rounds; ++r)
    for (Case& c : cases) c.chunk(collisions);
  std::vector<double> out;
  for (Case& c : cases) out.push_back(c.median());
  return out;
}
}  // namespace

// Random-access latency over a buffer of `bytes` (a pointer chase through a random cycle of cache
// lines): on a shared host the last-level cache left to this process varies, and large N follows
// it.
double chase_ns(size_t bytes) {
  const size_t lines = bytes / 64;
  std::vector<size_t> order(lines), next(lines * 8);
  std::iota(order.begin(), order.end(), size_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937_64(1));
  for (size_t k = 0; k < lines; ++k) next[order[k] * 8] = order[(k + 1) % lines] * 8;
  size_t p = 0;
  const long steps = 4000000;
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < steps; ++s) p = next[p];
  const double ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
      steps;
  return p == size_t(-1) ? 0.0 : ns;  // p is used, so the chase is not optimised away
}

// One engine per N, each warmed up for 100 collisions per disk (heat crosses the box).
std::vector<std::unique_ptr<Engine>> warmed_engines(const std::vector<long>& sizes, bool periodic) {
  std::vector<std::unique_ptr<Engine>> engines;
  for (long N : sizes) {
    engines.push_back(std::make_unique<Engine>(throughput_scene(N, periodic)));
    engines.back()->run(std::numeric_limits<double>::infinity(), 100 * N);
  }
  return engines;
}

// One engine per N, timed in interleaved rounds, so that all N see the same machine; best and
// median of the rounds.
void scaling(bool periodic) {
  const std::vector<long> sizes = {256, 4096, 65536};
  constexpr int kRounds = 5;
  const std::vector<std::unique_ptr<Engine>> engines = warmed_engines(sizes, periodic);
  std::vector<std::vector<double>> ns(engines.size());
  std::vector<double> events(engines.size()), stale(engines.size());
  for (int round = 0; round < kRounds; ++round)
    for (size_t k = 0; k < engines.size(); ++k) {
      Engine& e = *engines[k];
      const long start = e.totals().collisions, ev0 = e.totals().events,
                 st0 = e.totals().stale_events;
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
    fmt::print(
        "{:<10} {:>6} {:>10.3e} {:>10.3e} {:>9.1f} {:>9.1f} {:>7.2f}x {:>7.2f}x {:>8.2f} {:>6.3f} "
        "{:>6.0f}\n",
        periodic ? "periodic" : "sawtooth", sizes[k], 1e9 / best, 1e9 / median, best,
        best / events[k], best / base_best, median / base_median, events[k], stale[k],
        static_cast<double>(engines[k]->memory_bytes()) / sizes[k]);
    std::fflush(stdout);
  }
}

// Cost against the engine's size, sawtooth, N = 4096 ... 131072 (one engine each, interleaved
// rounds), next to the random-access latency over a buffer of the engine's own size, read before
// each round: the work per collision is the same at every N (callgrind, engine_instructions.sh), so
// what grows is the time of the lines that leave the caches.
void size_and_latency() {
  const std::vector<long> sizes = {4096, 16384, 32768, 65536, 131072};
  constexpr int kRounds = 5;
  const std::vector<std::unique_ptr<Engine>> engines = warmed_engines(sizes, false);
  std::vector<std::vector<double>> ns(engines.size()), lat(engines.size());
  for (int round = 0; round < kRounds; ++round)
    for (size_t k = 0; k < engines.size(); ++k) {
      Engine& e = *engines[k];
      lat[k].push_back(chase_ns(e.memory_bytes()));
      const long start = e.totals().collisions, collisions = 1000000;
      const std::clock_t t0 = std::clock();
      e.run(std::numeric_limits<double>::infinity(), start + collisions);
      ns[k].push_back(1e9 * static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC /
                      static_cast<double>(e.totals().collisions - start));
    }
  for (size_t k = 0; k < engines.size(); ++k) {
    std::sort(ns[k].begin(), ns[k].end());
    std::sort(lat[k].begin(), lat[k].end());
    fmt::print(
        "  N = {:<7} ({:5.1f} MB)  {:7.1f} ns/collision (median), {:6.1f} best, "
        "{:9.3e} collisions/s;  latency over {:5.1f} MB {:6.1f} ns (median)\n",
        sizes[k], static_cast<double>(engines[k]->memory_bytes()) / 1e6, ns[k][kRounds / 2],
        ns[k].front(), 1e9 / ns[k].front(), static_cast<double>(engines[k]->memory_bytes()) / 1e6,
        lat[k][kRounds / 2]);
    std::fflush(stdout);
  }
}

// The same engine with a switch off and on (one that never changes the dynamics), interleaved
// rounds, medians.
void switch_cost(const char* what, long N, int rounds, void (*set)(Engine&, bool)) {
  std::vector<Case> cases;
  for (bool on : {false, true}) {
    cases.emplace_back(throughput_scene(N, false), 0.0, Observe::None);
    set(*cases.back().e, on);
  }
  const std::vector<double> t = medians(cases, rounds, std::max(1000000L, 4 * N));
  fmt::print(
      "  N = {:<7} ({:4.0f} MB)  without {:7.1f}  with {:7.1f} ns/collision ({:+.1f} %)  {}\n", N,
      static_cast<double>(cases[0].e->memory_bytes()) / 1e6, t[0], t[1], 100 * (t[1] / t[0] - 1),
      what);
  std::fflush(stdout);
}
void look_ahead_cost(long N, int rounds) {
  switch_cost("look-ahead prefetch", N, rounds, [](Engine& e, bool on) { e.set_look_ahead(on); });
}
void deferred_writes_cost(long N, int rounds) {
  switch_cost("deferred ring writes", N, rounds,
              [](Engine& e, bool on) { e.set_deferred_ring_writes(on); });
}
void simd_pair_test_cost(long N, int rounds) {
  switch_cost("pair test 4 at a time (AVX2)", N, rounds,
              [](Engine& e, bool on) { e.set_simd_pair_test(on); });
}

// A stop flag attached but never raised: the event loop reads it where the epoch moves (every 4 N
// events), so this should cost nothing measurable.
void stop_flag_cost(long N, int rounds) {
  static const std::atomic<int> never{0};
  switch_cost("stop flag read every 4 N events", N, rounds,
              [](Engine& e, bool on) { e.set_stop_flag(on ? &never : nullptr, 3.0); });
}

int main(int argc, char** argv) {
  const bool large = argc > 1 && std::strcmp(argv[1], "--large") == 0;
  const bool stop_only = argc > 1 && std::strcmp(argv[1], "--stop-flag") == 0;
  if (argc > 1 && !large && !stop_only) {
    std::fprintf(stderr,
                 "bench_engine_throughput: unknown argument '%s' (allowed: --large, --stop-flag)\n",
                 argv[1]);
    return 2;
  }
  if (stop_only) {
    fmt::print("a stop flag attached against none, sawtooth, median of 15 interleaved rounds:\n");
    for (long N : {256L, 4096L, 65536L}) stop_flag_cost(N, 15);
    return 0;
  }
  // The probe before and after the table brackets what the host left this process meanwhile.
  const auto probe = [](const char* when) {
    fmt::print(
        "random-access latency {}: {:.1f} ns over 1 MB, {:.1f} ns over 4 MB, {:.1f} ns over "
        "16 MB\n",
        when, chase_ns(1 << 20), chase_ns(4 << 20), chase_ns(16 << 20));
  };
  probe("before");
  fmt::print("{:<10} {:>6} {:>10} {:>10} {:>9} {:>9} {:>8} {:>8} {:>8} {:>6} {:>6}\n", "boundary",
             "N", "coll/s", "coll/s", "ns/coll", "ns/event", "cost", "cost", "events", "stale",
             "bytes");
  fmt::print("{:<10} {:>6} {:>10} {:>10} {:>9} {:>9} {:>8} {:>8} {:>8} {:>6} {:>6}\n", "", "",
             "best", "median", "best", "best", "best", "median", "/coll", "/coll", "/disk");
  scaling(false);
  scaling(true);
  probe("after");
  fmt::print("\ncost against the engine's size, sawtooth, 5 interleaved rounds:\n");
  size_and_latency();
  fmt::print("\nhiding cache misses, sawtooth, median of interleaved rounds:\n");
  look_ahead_cost(65536, 7);
  deferred_writes_cost(65536, 7);
  if (large) look_ahead_cost(524288, 3), deferred_writes_cost(524288, 3);
  if (Engine::simd_available()) {
    fmt::print("\nthe pair test four candidates at a time against the scalar loop, sawtooth:\n");
    for (long N : {256L, 4096L, 65536L}) simd_pair_test_cost(N, 7);
  }
  // Optional effects and observers at N = 4096 between sawtooth walls, same seed, interleaved
  // rounds.
  const long N = 4096, n = 1000000;
  constexpr int kRounds = 7;
  EngineConfig off = throughput_scene(N, false);
  off.tc = 0.0;
  const EngineConfig on = throughput_scene(N, false);
  EngineConfig thermal = throughput_scene(N, false);
  thermal.right = {WallLawKind::Thermal, 0.0, 0.01};
  std::vector<Case> effects;
  effects.emplace_back(off, 0.0, Observe::None);
  effects.emplace_back(on, 0.0, Observe::None);
  effects.emplace_back(thermal, 0.0, Observe::None);
  effects.emplace_back(on, 100.0, Observe::None);
  effects.emplace_back(on, 1.0, Observe::None);
  const std::vector<double> e = medians(effects, kRounds, n);
  fmt::print("\nN = {} sawtooth, median of {} interleaved rounds of {} collisions:\n", N, kRounds,
             n);
  fmt::print("  TC off                       {:8.1f} ns/collision\n", e[0]);
  fmt::print("  TC on                        {:8.1f} ns/collision ({:+.1f} %)\n", e[1],
             100 * (e[1] / e[0] - 1));
  fmt::print("  thermal right wall (TC on)   {:8.1f} ns/collision ({:+.1f} % vs sawtooth)\n", e[2],
             100 * (e[2] / e[1] - 1));
  fmt::print("  diagnostics every 100 tau    {:8.1f} ns/collision ({:+.1f} %)\n", e[3],
             100 * (e[3] / e[1] - 1));
  fmt::print("  diagnostics every 1 tau      {:8.1f} ns/collision ({:+.1f} %)\n", e[4],
             100 * (e[4] / e[1] - 1));
  // Observers (TC on, blocks of 20 mean free times, stripes of width 1): none, the paper's set
  // (flight moments and collisional parts: n, T, q_kin, q_int, zeta, p_xx), and all (plus velocity
  // histograms in three stripes).
  std::vector<Case> observers;
  observers.emplace_back(on, 20.0, Observe::None);
  observers.emplace_back(on, 20.0, Observe::Paper);
  observers.emplace_back(on, 20.0, Observe::All);
  const std::vector<double> o = medians(observers, kRounds, n);
  fmt::print("\nobservers, N = {} sawtooth, blocks of 20 tau:\n", N);
  fmt::print("  none                         {:8.1f} ns/collision ({:.3g} collisions/s)\n", o[0],
             1e9 / o[0]);
  fmt::print("  paper set                    {:8.1f} ns/collision ({:+.1f} %)\n", o[1],
             100 * (o[1] / o[0] - 1));
  fmt::print("  all, with histograms         {:8.1f} ns/collision ({:+.1f} %)\n", o[2],
             100 * (o[2] / o[0] - 1));
  return 0;
}
