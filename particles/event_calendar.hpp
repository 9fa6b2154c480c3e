// Event calendar after Paul (2007): one pending event per particle, kept in a ring of time buckets
// (O(1) insert and removal through per-particle links), the current bucket as a small unsorted array
// searched linearly for the earliest event (it holds a few events: cheaper and more predictable than a
// heap; ties go to the lower particle index), and an overflow list for events beyond the ring, which is
// re-spread when the ring has been traversed. The bucket width adapts to the observed event rate.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

namespace granflux {

class EventCalendar {
 public:
  void reset(int n, double t0, double width) {
    nb_ = 1;
    while (nb_ < n) nb_ <<= 1;
    head_.assign(nb_, -1);
    next_.assign(n, -1), prev_.assign(n, -1), where_.assign(n, kNowhere), time_.assign(n, 0.0);
    over_head_ = -1;
    front_.clear();
    t0_ = t0;
    width_ = std::max(width, 1e-300);
    current_ = 0;
    size_ = 0;
    events_since_spread_ = 0;
  }
  bool empty() const { return size_ == 0; }
  size_t size() const { return size_; }

  // Sets particle i's pending event (replacing any earlier one).
  void insert(int i, double t) {
    remove(i);
    time_[i] = t;
    ++size_;
    const double rel = (t - t0_) / width_;
    const long b = rel < 0 ? -1 : static_cast<long>(std::min(rel, 4e18));
    if (b <= current_) {
      to_front(i);
    } else if (b < current_ + nb_) {
      link(i, static_cast<int>(b & (nb_ - 1)));
    } else {
      link(i, kOverflow);
    }
  }
  void remove(int i) {
    if (where_[i] == kNowhere) return;
    if (where_[i] == kFront) {
      const int last = front_.back();
      front_[next_[i]] = last;  // in the front, next_ holds the position in front_
      next_[last] = next_[i];
      front_.pop_back();
    } else {
      unlink(i);
    }
    where_[i] = kNowhere;
    --size_;
  }
  // The particle with the earliest pending event, and its time; the event stays pending.
  int top(double& t) {
    while (front_.empty()) {
      if (size_ == 0) return -1;
      advance_bucket();
    }
    int best = front_[0];
    double tb = time_[best];
    for (size_t k = 1; k < front_.size(); ++k) {
      const int i = front_[k];
      const double ti = time_[i];
      const bool earlier = ti < tb || (ti == tb && i < best);
      best = earlier ? i : best;
      tb = earlier ? ti : tb;
    }
    t = tb;
    return best;
  }
  void pop(int i) {
    remove(i);
    ++events_since_spread_;
  }
  size_t memory_bytes() const {
    return (head_.capacity() + next_.capacity() + prev_.capacity() + where_.capacity() + front_.capacity()) *
               sizeof(int) +
           time_.capacity() * sizeof(double);
  }

 private:
  static constexpr int kNowhere = -3, kFront = -2, kOverflow = -1;
  void to_front(int i) {
    where_[i] = kFront;
    next_[i] = static_cast<int>(front_.size());
    front_.push_back(i);
  }
  int& list_head(int where) { return where == kOverflow ? over_head_ : head_[where]; }
  void link(int i, int where) {
    where_[i] = where;
    int& h = list_head(where);
    prev_[i] = -1;
    next_[i] = h;
    if (h >= 0) prev_[h] = i;
    h = i;
  }
  void unlink(int i) {
    if (prev_[i] >= 0) next_[prev_[i]] = next_[i];
    else list_head(where_[i]) = next_[i];
    if (next_[i] >= 0) prev_[next_[i]] = prev_[i];
  }
  // Moves to the next bucket and loads it into the heap; after a full ring, re-spreads the overflow.
  void advance_bucket() {
    ++current_;
    if (current_ % nb_ == 0) respread();
    const int b = static_cast<int>(current_ & (nb_ - 1));
    for (int i = head_[b]; i >= 0;) {
      const int nx = next_[i];
      to_front(i);
      i = nx;
    }
    head_[b] = -1;
  }
  void respread() {
    // New width from the rate seen over the ring just traversed: about two events per bucket.
    const double span = nb_ * width_;
    if (events_since_spread_ > 0) width_ = std::clamp(2.0 * span / events_since_spread_, 1e-6 * width_, 1e6 * width_);
    events_since_spread_ = 0;
    t0_ += static_cast<double>(current_) * (span / nb_);
    current_ = 0;
    // Everything still in buckets or overflow is re-inserted relative to the new origin.
    std::vector<int> pending;
    for (int b = 0; b < nb_; ++b)
      for (int i = head_[b]; i >= 0; i = next_[i]) pending.push_back(i);
    for (int i = over_head_; i >= 0; i = next_[i]) pending.push_back(i);
    std::fill(head_.begin(), head_.end(), -1);
    over_head_ = -1;
    for (int i : pending) {
      where_[i] = kNowhere;
      --size_;
      insert(i, time_[i]);
    }
  }

  int nb_ = 1;
  std::vector<int> head_, next_, prev_, where_;
  std::vector<double> time_;
  int over_head_ = -1;
  std::vector<int> front_;
  double t0_ = 0.0, width_ = 1.0;
  long current_ = 0;
  size_t size_ = 0;
  long events_since_spread_ = 0;
};

}  // namespace granflux
