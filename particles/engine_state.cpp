// The engine's dynamic state as an exact vector of numbers (checkpoints): one serialize() defines
// the field order for saving and loading, so a restored engine continues bit for bit.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/error.hpp"
#include "core/units.hpp"
#include "particles/engine.hpp"

namespace granflux {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}

namespace {
// One field order for saving and loading: serialize() walks it with either archive.
// Infinite times ("no event", "never collided") are stored as +-1e308 so that the state stays
// finite.
constexpr double kStoredInfinity = 1e308;
struct SaveArchive {
  std::vector<double> out;
  void operator()(double& v) {
    out.push_back(std::isinf(v) ? std::copysign(kStoredInfinity, v) : v);
  }
  template <class T>
  void operator()(T& v) requires std::is_integral_v<T> {
    out.push_back(static_cast<double>(v));
  }
  void operator()(uint64_t& v) {
    out.push_back(static_cast<double>(v >> 32));
    out.push_back(static_cast<double>(v & 0xffffffffULL));
  }
  template <class T, class A>
  void operator()(std::vector<T, A>& v) {
    out.push_back(static_cast<double>(v.size()));
    for (auto& x : v) (*this)(x);
  }
};
struct LoadArchive {
  const std::vector<double>& in;
  size_t pos = 0;
  double next() {
    if (pos >= in.size())
      throw InputError("checkpoint: state vector is shorter than this engine's state");
    return in[pos++];
  }
  void operator()(double& v) {
    v = next();
    if (std::abs(v) >= kStoredInfinity) v = std::copysign(kInfinity, v);
  }
  template <class T>
  void operator()(T& v) requires std::is_integral_v<T> {
    v = static_cast<T>(next());
  }
  void operator()(uint64_t& v) {
    const uint64_t hi = static_cast<uint64_t>(next()), lo = static_cast<uint64_t>(next());
    v = (hi << 32) | lo;
  }
  template <class T, class A>
  void operator()(std::vector<T, A>& v) {
    const size_t n = static_cast<size_t>(next());
    if (n != v.size())
      throw InputError("checkpoint: array sizes do not match the scene (N or box changed?)");
    for (auto& x : v) (*this)(x);
  }
};
}  // namespace

template <class Archive>
void Engine::serialize(Archive& a) {
  double version = 5.0;  // 5: cells numbered in 2 x 2 tiles
  a(version);
  if (version != 5.0)
    throw InputError(fmt::format(
        "checkpoint: state version {} is not supported (this build reads version 5; a checkpoint "
        "of an earlier build cannot be resumed: rerun the scene from the start)",
        version));
  a(now_), a(kinetic_), a(kinetic0_), a(vxx_), a(mean_free_time_), a(watch_time_),
      a(watch_collisions_);
  a(same_time_events_), a(epoch_), a(epoch_events_);
  a(totals_.collisions), a(totals_.elastic_tc_collisions), a(totals_.events),
      a(totals_.stale_events);
  for (int s = 0; s < 2; ++s)
    a(totals_.wall_hits[s]), a(totals_.wall_energy[s]), a(totals_.wall_momentum[s]);
  a(totals_.collision_loss), a(totals_.virial), a(totals_.virial_xx),
      a(totals_.kinetic_time_integral);
  a(totals_.vxx_time_integral);
  uint64_t rs[4];
  for (int k = 0; k < 4; ++k) rs[k] = rng_.state()[k];
  for (auto& w : rs) a(w);
  rng_.set_state(rs);
  // Per-disk fields as columns; the calendar is not state (it is rebuilt).
  const size_t n = d_.size();
  std::vector<double> disks(5 * n), times(n);
  std::vector<uint32_t> counters(2 * n);
  std::vector<int> place(4 * n), partners(n);
  for (size_t i = 0; i < n; ++i) {
    const Disk& d = d_[i];
    double* r = &disks[5 * i];
    r[0] = d.x, r[1] = d.y, r[2] = d.vx, r[3] = d.vy, r[4] = d.t_last;
    times[i] = d.ev_t;
    counters[2 * i] = d.ctr, counters[2 * i + 1] = d.partner_ctr;
    // The slot is kept in the format (it is found again from the cells).
    place[4 * i] = cx_of(d), place[4 * i + 1] = cy_of(d),
              place[4 * i + 2] = slot_of(static_cast<int>(i), cell_index(cx_of(d), cy_of(d))),
              place[4 * i + 3] = d.type();
    partners[i] = d.partner;
  }
  a(disks), a(times), a(counters), a(place), a(partners), a(members_);
  for (size_t i = 0; i < n; ++i) {
    Disk& d = d_[i];
    const double* r = &disks[5 * i];
    d.x = r[0], d.y = r[1], d.vx = r[2], d.vy = r[3];
    d.t_last = r[4];
    d.ev_t = times[i];
    d.ctr = counters[2 * i], d.partner_ctr = counters[2 * i + 1];
    set_cx(d, place[4 * i]), set_cy(d, place[4 * i + 1]);
    d.set_type(static_cast<uint8_t>(place[4 * i + 3]));
    d.partner = partners[i];
  }
}

// A state read from a file is used only if it is one this engine could have made: every index in
// range and every disk in the cell it claims (a file edited by hand must not send the engine out of
// bounds).
void Engine::check_restored_state() const {
  const long N = cfg_.N;
  auto bad = [](const std::string& what) {
    throw InputError("checkpoint: the engine state is inconsistent: " + what);
  };
  for (int v : members_)
    if (v < -1 || v >= N) bad(fmt::format("a cell holds disk {} (allowed: 0 to {})", v, N - 1));
  long members = 0;
  for (int v : members_) members += v >= 0;
  if (members != N) bad(fmt::format("the cells hold {} disks, not N = {}", members, N));
  for (long i = 0; i < N; ++i) {
    const Disk& d = d_[i];
    if (cx_of(d) >= ncx_ || cy_of(d) >= ncy_ || d.type() > kCellY)
      bad(fmt::format("disk {} has cell ({}, {}) or event type {} out of range", i, cx_of(d),
                      cy_of(d), d.type()));
    if (d.type() == kCollision && (d.partner < 0 || d.partner >= N))
      bad(fmt::format("disk {} waits for partner {} (allowed: 0 to {})", i, d.partner, N - 1));
    const int* m = cell(cell_index(cx_of(d), cy_of(d)));
    if (std::find(m, m + stride_, static_cast<int>(i)) == m + stride_)
      bad(fmt::format("disk {} is not in the cell it claims", i));
    for (double v : {d.x, d.y, d.vx, d.vy})
      if (!std::isfinite(v)) bad(fmt::format("disk {} has a non-finite position or velocity", i));
  }
}

std::vector<double> Engine::state() const {
  SaveArchive a;
  const_cast<Engine*>(this)->serialize(a);  // the save archive only reads the fields
  return a.out;
}

void Engine::restore(const std::vector<double>& state) {
  LoadArchive a{state};
  serialize(a);
  if (a.pos != state.size())
    throw InputError("checkpoint: state vector is longer than this engine's state");
  check_restored_state();
  // The calendar holds no information beyond the pending event times: rebuild it.
  calendar_.reset(static_cast<int>(cfg_.N), now_,
                  EventCalendar::kPerBucket * mean_free_time_ / (3.0 * cfg_.N));
  for (int i = 0; i < cfg_.N; ++i)
    if (d_[i].type() != kNone) calendar_.insert(i, d_[i].ev_t);
  std::fill(t_seen_.begin(), t_seen_.end(), now_);
}

}  // namespace granflux
