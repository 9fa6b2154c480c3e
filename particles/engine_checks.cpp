// Diagnostics of the engine: kinetic energy and momentum recomputed from the velocities, the
// --check invariants (no overlap up to the clock's resolution; E - E0 = wall input - collisional
// loss), the smallest pair distance, the look-ahead's reach and the memory held.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "particles/engine.hpp"

namespace granflux {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

double Engine::recomputed_kinetic_energy() const {
  double e = 0;
  for (long i = 0; i < cfg_.N; ++i) e += 0.5 * (d_[i].vx * d_[i].vx + d_[i].vy * d_[i].vy);
  return e;
}

void Engine::momentum(double& px, double& py) const {
  px = py = 0;
  for (long i = 0; i < cfg_.N; ++i) px += d_[i].vx, py += d_[i].vy;
}

// --check: no overlap of i with the disks of its neighbour cells (O(1)), and every 1024 collisions
// the energy bookkeeping E - E0 = wall input - loss against a recomputation from the velocities
// (O(N)).
void Engine::check_invariants(int i) const {
  int* near = candidates_.data();  // free between a collision and the next prediction
  const int count = gather_around(cx_of(d_[i]), cy_of(d_[i]), near);
  for (int k = 0; k < count; ++k) {
    const int j = near[k];
    if (j == i) continue;
    double rx = x(i) - x(j), ry = y(i) - y(j);
    wrap_x(rx);
    wrap_y(ry);
    // Contact times carry the resolution of the absolute clock, eps |t|: the tolerated overlap is
    // that times a generous speed (four thermal speeds), 1e-9 while t is small.
    const double speed = 4 * std::sqrt(2 * kinetic_ / cfg_.N);
    const double tolerance =
        1e-9 + 16 * std::numeric_limits<double>::epsilon() * std::abs(now_) * speed;
    if (rx * rx + ry * ry < (1.0 - tolerance) * (1.0 - tolerance))
      throw ComputeError(fmt::format(
          "--check: disks {} and {} overlap at t = {:.9g} (distance {:.12f}, tolerance {:.1e})", i,
          j, now_, std::sqrt(rx * rx + ry * ry), tolerance));
  }
  if (totals_.collisions % 1024 == 0) {
    const double e = recomputed_kinetic_energy();
    const double books =
        kinetic0_ + totals_.wall_energy[0] + totals_.wall_energy[1] - totals_.collision_loss;
    const double scale = kinetic0_ + std::abs(totals_.wall_energy[0]) +
                         std::abs(totals_.wall_energy[1]) + totals_.collision_loss;
    if (std::abs(e - books) > 1e-9 * scale)
      throw ComputeError(
          fmt::format("--check: energy bookkeeping off by {:.3e} (relative) at t = {:.9g}",
                      (e - books) / scale, now_));
  }
}

bool Engine::look_ahead_covers_neighbourhoods() const {
  const auto line = [](const int* p) { return reinterpret_cast<uintptr_t>(p) / 64; };
  for (int cx = 0; cx < ncx_; ++cx)
    for (int cy = 0; cy < ncy_; ++cy) {
      std::vector<uintptr_t> fetched;
      for_each_line_around(cx, cy, [&](const int* p) { fetched.push_back(line(p)); });
      const Around cols = cols_[cx], rows = rows_[cy];
      for (int r = 0; r < rows.n; ++r)
        for (int c = 0; c < cols.n; ++c) {
          const uintptr_t l = line(cell(rows.v[r] + cols.v[c]));
          if (std::find(fetched.begin(), fetched.end(), l) == fetched.end()) return false;
        }
    }
  return true;
}

size_t Engine::memory_bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return bytes(d_) + bytes(t_seen_) + bytes(members_) + bytes(candidates_) + bytes(meetings_) +
         bytes(cols_) + bytes(rows_) + calendar_.memory_bytes();
}

double Engine::min_distance() const {
  double best = kInf;
  for (int i = 0; i < cfg_.N; ++i)
    for (int j = i + 1; j < cfg_.N; ++j) {
      double rx = x(i) - x(j), ry = y(i) - y(j);
      wrap_x(rx);
      wrap_y(ry);
      best = std::min(best, std::sqrt(rx * rx + ry * ry));
    }
  return best;
}

}  // namespace granflux
