// Look-ahead prefetch for engines beyond the caches: a software pipeline over the calendar's
// buckets (ticket line, then disks, then partners and cells, then the disks in those cells). It
// only reads and touches caches, so the dynamics do not depend on it (test
// Engine.LookAheadChangesNoBit).
#include <cstddef>

#include "particles/engine.hpp"

namespace granflux {

// The leading cells (see leading_cells) of the crossing that disk i has scheduled.
int Engine::crossing_cells(int i, uint8_t type, int* out) const {
  const Disk& d = d_[i];
  int cx = cx_of(d), cy = cy_of(d);
  const int step = (type == kCellX ? d.vx : d.vy) > 0 ? 1 : -1;
  if (type == kCellX)
    cx = (cx + step + ncx_) % ncx_;
  else
    cy = (cy + step + ncy_) % ncy_;
  return leading_cells(cx, cy, type, step, out);
}

// A software pipeline over the buckets, one stage per bucket, so that an event finds its data in
// cache when the engine outgrows the caches: three buckets ahead the bucket's ticket line, two
// ahead the disks named on it, one ahead their partners and the cells around them, and for the
// front the disks in those cells; for a crossing, the cells it brings into reach instead. It costs
// some 16 % more instructions, so smaller engines (whose data stay in cache) skip it.
void Engine::prefetch_ahead() const {
  calendar_.prefetch_ahead(3);
  calendar_.for_each_ahead(2, [this](EventCalendar::Ticket i) { __builtin_prefetch(&d_[i]); });
  calendar_.for_each_ahead(1, [this](EventCalendar::Ticket i) {
    const Disk& d = d_[i];
    if (!calendar_.in_bucket_ahead(1, d.ev_t)) return;  // a stale ticket
    const uint8_t type = d.type();
    if (type == kCellX || type == kCellY) {  // it will read the cells it brings into reach
      int cells[3];
      const int n = crossing_cells(i, type, cells);
      for (int k = 0; k < n; ++k) __builtin_prefetch(cell(cells[k]));
      if (d.partner >= 0) __builtin_prefetch(&d_[d.partner]);
      return;
    }
    for_each_line_around(cx_of(d), cy_of(d), [](const int* line) { __builtin_prefetch(line); });
    if (type == kCollision) __builtin_prefetch(&d_[d.partner]);
  });
  calendar_.for_each_front([this](const EventCalendar::Entry& e) {
    const Disk& p = d_[e.i];
    int* cand = candidates_.data();
    const uint8_t type = p.type();
    int n = 0;
    if (type == kCellX || type == kCellY) {
      int cells[3];
      const int m = crossing_cells(e.i, type, cells);
      for (int k = 0; k < m; ++k) n = gather_cell(cells[k], cand, n);
    } else {
      n = gather_around(cx_of(p), cy_of(p), cand);
    }
    for (int k = 0; k < n; ++k) __builtin_prefetch(&d_[cand[k]]);
  });
}

}  // namespace granflux
