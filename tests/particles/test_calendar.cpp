// The event calendar against a second method: an ordered set of (time, particle) with eager
// removal. Random insertions, replacements (stale entries, and copies where a replacement lands in
// the same bucket or at the same time), far-future events (overflow) and rate changes (width
// rebuilds) must come out in exactly the same order.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "particles/event_calendar.hpp"

namespace granflux {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

struct Reference {
  std::set<std::pair<double, int>> order;
  std::vector<double> time;
  explicit Reference(int n) : time(n, -1.0) {}
  void set(int i, double t) {
    if (time[i] >= 0) order.erase({time[i], i});
    time[i] = t;
    order.insert({t, i});
  }
  void drop(int i) {
    if (time[i] >= 0) order.erase({time[i], i});
    time[i] = -1.0;
  }
};

// Runs `events` pops; after each, the popped particle and `touch` random others get new times drawn
// from `delay(rng)` after the current time (a replacement leaves a stale entry in the calendar).
template <class Delay>
void agree_once(int n, long events, int touch, double width, Delay delay, uint64_t seed,
                bool deferred) {
  std::mt19937_64 rng(seed);
  EventCalendar cal;
  cal.set_deferred_writes(deferred);  // as large rings do, or small ones
  cal.reset(n, 0.0, width);
  // The calendar keeps no times of its own; a popped particle has none until it is rescheduled.
  std::vector<double> when(n, kNever);
  Reference ref(n);
  auto time = [&](int i) { return when[i]; };
  auto schedule = [&](int i, double t) {
    when[i] = t;
    cal.insert(i, t);
    ref.set(i, t);
  };
  for (int i = 0; i < n; ++i) schedule(i, delay(rng));
  long inserted = n;
  std::uniform_int_distribution<int> pick(0, n - 1);
  double now = 0.0;
  for (long k = 0; k < events; ++k) {
    double t;
    const int i = cal.top(t, time);
    ASSERT_FALSE(ref.order.empty());
    const auto [t_ref, i_ref] = *ref.order.begin();
    ASSERT_EQ(i, i_ref) << "event " << k;
    ASSERT_EQ(t, t_ref) << "event " << k;
    ASSERT_GE(t, now);
    now = t;
    cal.pop();
    ref.drop(i);
    when[i] = kNever;
    schedule(i, now + delay(rng));
    for (int m = 0; m < touch; ++m) schedule(pick(rng), now + delay(rng));
    // The count of stored entries bounds the pending events from above and the insertions not
    // yet popped from below: a ticket dropped twice, or never, breaks one side.
    inserted += 1 + touch;
    ASSERT_GE(cal.stored(), static_cast<long>(ref.order.size())) << "event " << k;
    ASSERT_LE(cal.stored(), inserted - (k + 1)) << "event " << k;
  }
}
// With ring writes at once (small rings) and one insertion late (large rings).
template <class Delay>
void agree(int n, long events, int touch, double width, Delay delay, uint64_t seed) {
  for (bool deferred : {false, true}) {
    SCOPED_TRACE(deferred ? "deferred ring writes" : "immediate ring writes");
    agree_once(n, events, touch, width, delay, seed, deferred);
  }
}

TEST(EventCalendar, MatchesAnOrderedSetWithReplacements) {
  std::exponential_distribution<double> d(1.0);
  agree(
      1000, 200000, 1, 2e-3, [&](auto& r) { return d(r); }, 1);
}

TEST(EventCalendar, TiesGoToTheLowerParticle) {
  // Times on a coarse lattice: many exact ties, within and across buckets.
  std::uniform_int_distribution<int> d(0, 20);
  agree(
      300, 50000, 2, 0.01, [&](auto& r) { return 0.05 * d(r); }, 2);
}

TEST(EventCalendar, FarEventsAndRateChangesRebuild) {
  // A heavy tail (overflow beyond the ring) and a width far off the event rate (rebuilds).
  std::lognormal_distribution<double> d(0.0, 3.0);
  agree(
      500, 100000, 1, 1e-6, [&](auto& r) { return d(r); }, 3);
  agree(
      500, 100000, 1, 1e3, [&](auto& r) { return d(r); }, 4);
}

TEST(EventCalendar, EmptyAfterAllRemoved) {
  EventCalendar cal;
  cal.reset(4, 0.0, 1.0);
  for (int i = 0; i < 4; ++i) cal.insert(i, 1.0 + i);
  double t;
  // Every particle's event cancelled: all entries stale.
  EXPECT_EQ(cal.top(t, [](int) { return kNever; }), -1);
  EXPECT_EQ(cal.stored(), 0);
}

}  // namespace
}  // namespace granflux
