// Cell membership: each cell's disks fill the first of its fixed slots (-1 after them), so a dense
// cell of 4 slots is one 16-byte block whose count is read from the sign bits; the 3 x 3 cells
// around a disk are gathered row by row into one candidate list for the pair test, from tables of
// each column's and row's neighbours.
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#ifdef __SSE2__
#include <immintrin.h>
#endif

#include "core/error.hpp"
#include "particles/engine.hpp"

namespace granflux {

void Engine::insert_in_cell(int i) {
  Disk& d = d_[i];
  const double s = since_epoch();
  set_cx(d, std::clamp(static_cast<int>((d.x + d.vx * s + cfg_.Lx / 2) / cell_w_), 0, ncx_ - 1));
  set_cy(d, std::clamp(static_cast<int>((d.y + d.vy * s) / cell_h_), 0, ncy_ - 1));
  link(i);
}

int Engine::cell_count(int c) const {
  const int* m = cell(c);
  int n = 0;
  while (n < stride_ && m[n] >= 0) ++n;
  return n;
}

int Engine::slot_of(int i, int c) const {
  const int* m = cell(c);
  int s = 0;
  while (m[s] != i) ++s;  // i is a member
  return s;
}

void Engine::link(int i) {
  const Disk& p = d_[i];
  const int c = cell_index(cx_of(p), cy_of(p)), count = cell_count(c);
  if (count == stride_)
    throw ComputeError(
        fmt::format("cell ({}, {}) holds more than {} disks: overlapping disks at t = {:.9g}",
                    cx_of(p), cy_of(p), stride_, now_));
  cell(c)[count] = i;
}

// The last member takes the place of the one leaving, so that the slots stay filled from the first.
// The slot is found by search (the cell is one block), which spares a slot field in the record and
// a write to the moved member's.
void Engine::remove_from_cell(int i) {
  const Disk& p = d_[i];
  const int c = cell_index(cx_of(p), cy_of(p)), last_slot = cell_count(c) - 1;
  int* m = cell(c);
  m[slot_of(i, c)] = m[last_slot];
  m[last_slot] = -1;
}

// A dense cell is copied as one block and its count read from the sign bits of its slots (members
// first, so the count is the position of the first empty slot); larger cells block by block until
// one is not full.
[[gnu::always_inline]] inline int append_block(const int* m, int* out, int pos) {
#ifdef __SSE2__
  const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(m));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out + pos), v);
  return pos + __builtin_ctz(static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(v))) | 16u);
#else
  std::memcpy(out + pos, m, 4 * sizeof(int));
  return pos + (m[0] >= 0) + (m[1] >= 0) + (m[2] >= 0) + (m[3] >= 0);
#endif
}
int Engine::gather_cell(int c, int* out, int pos) const {
  const int* m = cell(c);
  if (stride_ == 4) return append_block(m, out, pos);
  for (int s = 0; s < stride_; s += 4) {
    const int end = append_block(m + s, out, pos);
    if (end - pos < 4) return end;
    pos = end;
  }
  return pos;
}

// Row by row (rows y outer, columns x inner), so that each row's cells are adjacent in memory.
int Engine::gather_around(int cx, int cy, int* __restrict out) const {
  const Around cols = cols_[cx], rows = rows_[cy];
  if (stride_ != 4) {
    int pos = 0;
    for (int r = 0; r < rows.n; ++r)
      for (int k = 0; k < cols.n; ++k) pos = gather_cell(rows.v[r] + cols.v[k], out, pos);
    return pos;
  }
  const int* const base = members_.data();
  int pos = 0;
  for (int r = 0; r < rows.n; ++r) {
    const int* row = base + 4 * static_cast<ptrdiff_t>(rows.v[r]);
    for (int k = 0; k < cols.n; ++k) pos = append_block(row + 4 * cols.v[k], out, pos);
  }
  return pos;
}

void Engine::build_neighbour_tables() {
  auto around = [](int c, int n, bool periodic, auto part) {
    Around a{{0, 0, 0}, 0, 0};
    for (int d = -1; d <= 1; ++d) {
      int u = c + d;
      if (u < 0 || u >= n) {
        if (!periodic) continue;
        u = (u + n) % n;
      }
      if (std::find(a.v, a.v + a.n, part(u)) == a.v + a.n) a.v[a.n++] = part(u);
    }
    return a;
  };
  for (int cx = 0; cx < ncx_; ++cx) cols_.push_back(around(cx, ncx_, cfg_.periodic_x, col_part));
  // Cells of up to 8 slots lie two to a line in 2 x 2 tiles, so that the first and the last of
  // three columns hold the middle one, but for the last column of an odd periodic grid, whose
  // neighbours wrap around to a third tile; larger cells (dilute gases) start a line each.
  for (Around& a : cols_) {
    const auto tile = [&a](int k) { return a.v[k] >> 2; };
    a.middle_line = a.n == 3 && (stride_ > 8 || (tile(1) != tile(0) && tile(1) != tile(2)));
  }
  const auto row = [this](int cy) { return row_part(cy); };
  for (int cy = 0; cy < ncy_; ++cy) rows_.push_back(around(cy, ncy_, true, row));
}

}  // namespace granflux
