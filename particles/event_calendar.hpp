// Event calendar after Paul (2007): a ring of time buckets over absolute bucket numbers
// b = floor((t - T0) / width), an unsorted current bucket (the "front", a few events searched with
// selects; ties go to the lower particle index) and an overflow list beyond the ring. A ring bucket
// owns half a cache line of particle tickets, with spill lines linked when it fills, so that an
// insertion appends to a fixed place (a store only: the counts are a separate, cached array) and
// taking a bucket reads one line whose address is known in advance. The event times stay with the
// particles: the caller's time(i) gives particle i's scheduled time. A replaced event is not
// removed; its ticket is dropped when reached, for its particle's time is then in another bucket
// (or differs from the entry's). A ticket left in the bucket of its particle's new time stands for
// that same event: the copy reached second finds the time moved on, or is again the particle's
// event at that time, so the events come out exactly as from a calendar without copies.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace granflux {

class EventCalendar {
 public:
  // Events per bucket the width aims at: the ring then spans most pending events (fewer go to the
  // overflow), and the front stays a handful of entries.
  static constexpr double kPerBucket = 4.0;
  using Ticket = int32_t;  // a particle
  struct Entry {           // in the front and the overflow, with its time
    double t;
    int32_t i;
  };

  // Empty calendar for about n pending events; bucket b covers [t0 + b width, t0 + (b + 1) width).
  void reset(int n, double t0, double width) {
    nb_ = 1;
    while (nb_ < n) nb_ <<= 1;
    own_.assign(static_cast<size_t>(nb_), Own{});
    count_.assign(static_cast<size_t>(nb_), 0);
    spill_.clear(), front_.clear(), overflow_.clear();
    free_ = -1;
    deferred_ = -1;
    defer_ = static_cast<size_t>(nb_) * sizeof(Own) > defer_beyond_;
    t0_ = t0;
    width_ = std::max(width, 1e-300);
    inv_width_ = 1.0 / width_;
    current_ = 0;
    entries_ = 0;
    popped_ = 0;
  }

  // Rings beyond 1 MiB (the L2 cache) write each ticket one insertion late (see defer()); this
  // makes the choice for every ring from now on, resets included. For tests and benchmarks.
  void set_deferred_writes(bool on) {
    flush_deferred();
    defer_beyond_ = on ? 0 : std::numeric_limits<size_t>::max();
    defer_ = on;
  }
  bool deferred_writes() const { return defer_; }

  // Schedules particle i at time t, which the caller's time(i) gives from now on; any earlier
  // entry of i is then stale.
  void insert(int i, double t) {
    ++entries_;
    const long b = bucket_of(t);
    if (b <= current_)
      front_.push_back({t, i});
    else if (b < current_ + nb_)
      defer_ ? defer(static_cast<size_t>(b & (nb_ - 1)), i)
             : push(static_cast<size_t>(b & (nb_ - 1)), i);
    else
      overflow_.push_back({t, i});
  }

  // The earliest valid entry: its particle, or -1 when nothing is pending; t receives its time.
  // pop() then removes it.
  template <class Time>
  int top(double& t, const Time& time) {
    for (;;) {
      int best = -1;  // as unsigned above every particle, so that the first valid entry wins
      double tb = std::numeric_limits<double>::infinity();
      size_t at = 0;
      for (size_t k = 0; k < front_.size();) {
        const Entry& e = front_[k];
        if (time(e.i) != e.t) {
          front_[k] = front_.back();
          front_.pop_back();
          --entries_;
          continue;
        }
        // Masks rather than branches: which entry is earliest is random. Equal times keep the same
        // minimum, so tb is a plain min.
        const bool earlier =
            (e.t < tb) | ((e.t == tb) & (static_cast<unsigned>(e.i) < static_cast<unsigned>(best)));
        const size_t keep = static_cast<size_t>(earlier) - 1;  // 0 if earlier, all ones if not
        const int keep_i = static_cast<int>(earlier) - 1;
        best = (best & keep_i) | (e.i & ~keep_i);
        at = (at & keep) | (k & ~keep);
        tb = std::min(tb, e.t);
        ++k;
      }
      if (best >= 0) {
        t = tb;
        top_ = at;
        return best;
      }
      if (entries_ == 0) return -1;
      advance_bucket(time);
    }
  }
  void pop() {
    front_[top_] = front_.back();
    front_.pop_back();
    --entries_;
    ++popped_;
  }

  // For looking ahead (prefetching): the absolute number of the front bucket, which changes when
  // the front is refilled; the front's entries; and the tickets of the bucket `ahead` (< ring size)
  // after the front, stale ones included (a deferred ticket not yet written is missed), and
  // whether time t falls in that bucket.
  long current_bucket() const { return current_; }
  // Entries held, stale ones included (at least the pending events, at most those inserted and
  // not yet popped or dropped).
  long stored() const { return entries_; }
  template <class F>
  void for_each_front(const F& f) const {
    for (const Entry& e : front_) f(e);
  }
  template <class F>
  void for_each_ahead(int ahead, const F& f) const {
    const Own& own = own_[slot_ahead(ahead)];
    for (int s = 0; s < count_[slot_ahead(ahead)]; ++s) f(own.tickets[s]);
    for (int32_t k = own.next; k >= 0; k = spill_[static_cast<size_t>(k)].next) {
      const Chunk& c = spill_[static_cast<size_t>(k)];
      for (int s = 0; s < c.count; ++s) f(c.tickets[s]);
    }
  }
  bool in_bucket_ahead(int ahead, double t) const { return bucket_of(t) == current_ + ahead; }
  void prefetch_ahead(int ahead) const { __builtin_prefetch(&own_[slot_ahead(ahead)]); }

  size_t memory_bytes() const {
    return own_.capacity() * sizeof(Own) + spill_.capacity() * sizeof(Chunk) + count_.capacity() +
           (front_.capacity() + overflow_.capacity()) * sizeof(Entry);
  }

 private:
  // Bucket b owns own_[b], half a cache line (its count is count_[b]); its next is the newest
  // spill chunk (a line, in spill_), whose next is the one before. Freed spill chunks are reused
  // last-in first-out.
  static constexpr int kOwn = 7, kSpill = 14;
  struct alignas(32) Own {
    int32_t next = -1;
    Ticket tickets[kOwn];
  };
  struct alignas(64) Chunk {
    int32_t next = -1;
    int32_t count = 0;
    Ticket tickets[kSpill];
  };

  size_t slot_ahead(int ahead) const { return static_cast<size_t>((current_ + ahead) & (nb_ - 1)); }
  // Monotone in t, so that a later bucket never holds an earlier event.
  long bucket_of(double t) const {
    const double rel = (t - t0_) * inv_width_;
    return rel < 0 ? -1 : static_cast<long>(std::min(rel, 4e18));
  }
  // A ring ticket is written one insertion late: its line is requested now (for writing) and
  // stored to when the next ticket comes, or before a bucket is taken. The line, rarely cached in
  // large engines, then arrives while other work goes on instead of holding up the stores behind
  // it.
  void defer(size_t b, Ticket e) {
    flush_deferred();
    __builtin_prefetch(&own_[b], 1);
    deferred_ = static_cast<long>(b);
    deferred_ticket_ = e;
  }
  void flush_deferred() {
    if (deferred_ >= 0) push(static_cast<size_t>(deferred_), deferred_ticket_);
    deferred_ = -1;
  }
  // The own line's count lives in count_, so that appending to a bucket is a store to a line that
  // need not be read first (the ring is larger than the caches).
  void push(size_t b, Ticket e) {
    uint8_t& n = count_[b];
    if (n < kOwn) {
      own_[b].tickets[n++] = e;
      return;
    }
    // Rare: the bucket's own place is full.
    int32_t k = own_[b].next;
    if (k < 0 || spill_[static_cast<size_t>(k)].count == kSpill) {
      int32_t fresh = free_;
      if (fresh >= 0) {
        free_ = spill_[static_cast<size_t>(fresh)].next;
      } else {
        fresh = static_cast<int32_t>(spill_.size());
        spill_.emplace_back();
      }
      spill_[static_cast<size_t>(fresh)] = Chunk{k, 0, {}};
      own_[b].next = k = fresh;
    }
    Chunk& c = spill_[static_cast<size_t>(k)];
    c.tickets[c.count++] = e;
  }
  // Appends the valid tickets of ring slot b (absolute bucket a), with their times, to out and
  // frees its spill chunks. A ticket is valid when its particle's time is in bucket a.
  template <class Time>
  void take_bucket(size_t b, long a, const Time& time, std::vector<Entry>& out) {
    auto keep = [&](Ticket i) {
      const double t = time(i);
      if (bucket_of(t) == a)
        out.push_back({t, i});
      else
        --entries_;
    };
    Own& own = own_[b];
    for (int s = 0; s < count_[b]; ++s) keep(own.tickets[s]);
    count_[b] = 0;
    for (int32_t k = own.next; k >= 0;) {
      Chunk& c = spill_[static_cast<size_t>(k)];
      for (int s = 0; s < c.count; ++s) keep(c.tickets[s]);
      const int32_t next = c.next;
      c.count = 0;
      c.next = free_;
      free_ = k;
      k = next;
    }
    own.next = -1;
  }
  // Moves to the next bucket and makes it the front. Once per ring the overflow is brought in, and
  // the width is re-fitted (a full rebuild) when the ring saw under half or over twice kPerBucket
  // events per bucket.
  template <class Time>
  void advance_bucket(const Time& time) {
    flush_deferred();
    ++current_;
    if ((current_ & (nb_ - 1)) == 0) {
      const double per_bucket = static_cast<double>(popped_) / nb_;
      popped_ = 0;
      if (per_bucket < 0.5 * kPerBucket || per_bucket > 2.0 * kPerBucket)
        return rebuild(time, std::clamp(per_bucket, 1e-6, 1e6));
      std::vector<Entry> far;
      far.swap(overflow_);
      for (const Entry& e : far) {
        --entries_;
        if (time(e.i) == e.t) insert(e.i, e.t);
      }
    }
    take_bucket(static_cast<size_t>(current_ & (nb_ - 1)), current_, time, front_);
  }
  // All valid entries re-inserted with a width of about kPerBucket events per bucket, from the
  // front.
  template <class Time>
  void rebuild(const Time& time, double per_bucket) {
    std::vector<Entry> all;
    all.swap(overflow_);
    // At a ring boundary slot b holds bucket current_ + b (current_ itself not yet taken).
    for (size_t b = 0; b < static_cast<size_t>(nb_); ++b)
      take_bucket(b, current_ + static_cast<long>(b), time, all);
    const double origin = t0_ + static_cast<double>(current_) * width_;
    const double width = width_ * kPerBucket / per_bucket;
    const int n = nb_;
    reset(n, origin, width);
    for (const Entry& e : all)
      if (time(e.i) == e.t) insert(e.i, e.t);  // bucket 0 and earlier: the front
  }

  int nb_ = 1;
  std::vector<Own> own_;
  std::vector<Chunk> spill_;
  std::vector<uint8_t> count_;  // tickets in each own place
  // Rings beyond this many bytes defer their writes (see defer()); smaller ones write at once.
  size_t defer_beyond_ = size_t{1} << 20;
  bool defer_ = false;
  long deferred_ = -1;  // the bucket of the ticket not yet written, or -1
  Ticket deferred_ticket_{};
  int32_t free_ = -1;
  std::vector<Entry> front_, overflow_;
  double t0_ = 0.0, width_ = 1.0, inv_width_ = 1.0;
  long current_ = 0;  // absolute number of the front bucket
  long entries_ = 0;  // stored entries, stale ones included
  long popped_ = 0;   // events taken since the last ring boundary
  size_t top_ = 0;    // position in the front of the last top()
};

}  // namespace granflux
