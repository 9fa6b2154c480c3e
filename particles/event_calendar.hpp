// Event calendar after Paul (2007): a ring of time buckets over absolute bucket numbers
// b = floor((t - T0) / width), an unsorted current bucket (the "front", a few events searched with
// selects; ties go to the lower particle index) and an overflow list beyond the ring. Entries are
// self-contained (time, particle, stamp) in list nodes, and a replaced event is not unlinked: its
// entry goes stale (the particle's stamp moved on) and is dropped when it is reached. So an
// insertion writes one recently freed node, and no event touches another particle's calendar data.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace granflux {

class EventCalendar {
 public:
  // Events per bucket the width aims at: the ring then spans most pending events (fewer go to the
  // overflow), and the front stays a handful of entries.
  static constexpr double kPerBucket = 4.0;
  struct Entry {
    double t;
    int32_t i;
    uint32_t stamp;
  };

  // Empty calendar for about n pending events; bucket b covers [t0 + b width, t0 + (b + 1) width).
  void reset(int n, double t0, double width) {
    nb_ = 1;
    while (nb_ < n) nb_ <<= 1;
    heads_.assign(static_cast<size_t>(nb_), -1);
    nodes_.clear(), front_.clear(), overflow_.clear();
    free_ = -1;
    t0_ = t0;
    width_ = std::max(width, 1e-300);
    current_ = 0;
    entries_ = 0;
    popped_ = 0;
  }

  // Schedules particle i at time t; the caller's stamp for i has moved on, so any earlier entry is
  // stale.
  void insert(int i, double t, uint32_t stamp) {
    const Entry e{t, i, stamp};
    ++entries_;
    const long b = bucket_of(t);
    if (b <= current_)
      front_.push_back(e);
    else if (b < current_ + nb_)
      push(static_cast<size_t>(b & (nb_ - 1)), e);
    else
      overflow_.push_back(e);
  }

  // The earliest valid entry (valid(entry) says whether it is still the particle's event): its
  // particle, or -1 when nothing is pending; t receives its time. pop() then removes it.
  template <class Valid>
  int top(double& t, const Valid& valid) {
    for (;;) {
      int best = -1;
      double tb = 0;
      size_t at = 0;
      for (size_t k = 0; k < front_.size();) {
        const Entry& e = front_[k];
        if (!valid(e)) {
          front_[k] = front_.back();
          front_.pop_back();
          --entries_;
          continue;
        }
        const bool earlier = best < 0 || e.t < tb || (e.t == tb && e.i < best);
        best = earlier ? e.i : best;
        tb = earlier ? e.t : tb;
        at = earlier ? k : at;
        ++k;
      }
      if (best >= 0) {
        t = tb;
        top_ = at;
        return best;
      }
      if (entries_ == 0) return -1;
      advance_bucket(valid);
    }
  }
  void pop() {
    front_[top_] = front_.back();
    front_.pop_back();
    --entries_;
    ++popped_;
  }

  size_t memory_bytes() const {
    return heads_.capacity() * sizeof(int32_t) + nodes_.capacity() * sizeof(Node) +
           (front_.capacity() + overflow_.capacity()) * sizeof(Entry);
  }

 private:
  // An entry in a bucket's singly linked list; freed nodes are reused last-in first-out, so that an
  // insertion writes a node that is still in cache.
  struct Node {
    Entry e;
    int32_t next;
  };

  // Monotone in t, so that a later bucket never holds an earlier event.
  long bucket_of(double t) const {
    const double rel = (t - t0_) / width_;
    return rel < 0 ? -1 : static_cast<long>(std::min(rel, 4e18));
  }
  void push(size_t b, const Entry& e) {
    int32_t k = free_;
    if (k >= 0) {
      free_ = nodes_[k].next;
    } else {
      k = static_cast<int32_t>(nodes_.size());
      nodes_.emplace_back();
    }
    nodes_[k] = {e, heads_[b]};
    heads_[b] = k;
  }
  template <class Valid>
  void take_bucket(size_t b, const Valid& valid, std::vector<Entry>& out) {
    for (int32_t k = heads_[b]; k >= 0;) {
      Node& n = nodes_[k];
      if (valid(n.e))
        out.push_back(n.e);
      else
        --entries_;
      const int32_t next = n.next;
      n.next = free_;
      free_ = k;
      k = next;
    }
    heads_[b] = -1;
  }
  // Moves to the next bucket and makes it the front. Once per ring the overflow is brought in, and
  // the width is re-fitted (a full rebuild) when the ring saw under half or over twice kPerBucket
  // events per bucket.
  template <class Valid>
  void advance_bucket(const Valid& valid) {
    ++current_;
    if ((current_ & (nb_ - 1)) == 0) {
      const double per_bucket = static_cast<double>(popped_) / nb_;
      popped_ = 0;
      if (per_bucket < 0.5 * kPerBucket || per_bucket > 2.0 * kPerBucket)
        return rebuild(valid, std::clamp(per_bucket, 1e-6, 1e6));
      std::vector<Entry> far;
      far.swap(overflow_);
      for (const Entry& e : far) {
        --entries_;
        if (valid(e)) insert(e.i, e.t, e.stamp);
      }
    }
    take_bucket(static_cast<size_t>(current_ & (nb_ - 1)), valid, front_);
  }
  // All valid entries re-inserted with a width of about kPerBucket events per bucket, from the
  // front.
  template <class Valid>
  void rebuild(const Valid& valid, double per_bucket) {
    std::vector<Entry> all;
    all.swap(overflow_);
    for (size_t b = 0; b < heads_.size(); ++b) take_bucket(b, valid, all);
    const double origin = t0_ + static_cast<double>(current_) * width_;
    const double width = width_ * kPerBucket / per_bucket;
    const int n = nb_;
    reset(n, origin, width);
    for (const Entry& e : all)
      if (valid(e)) insert(e.i, e.t, e.stamp);  // bucket 0 and earlier go straight to the front
  }

  int nb_ = 1;
  std::vector<int32_t> heads_;  // per bucket its newest node, or -1
  std::vector<Node> nodes_;
  int32_t free_ = -1;
  std::vector<Entry> front_, overflow_;
  double t0_ = 0.0, width_ = 1.0;
  long current_ = 0;  // absolute number of the front bucket
  long entries_ = 0;  // stored entries, stale ones included
  long popped_ = 0;   // events taken since the last ring boundary
  size_t top_ = 0;    // position in the front of the last top()
};

}  // namespace granflux
