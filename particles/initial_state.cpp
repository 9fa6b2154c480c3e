// Initial state: random sequential insertion of non-overlapping disks (checked on the cell grid),
// or a square lattice where insertion would not finish (it melts); Maxwellian velocities with zero
// total momentum, rescaled to exactly N T.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"
#include "particles/engine.hpp"

namespace granflux {

void Engine::place_initial(Rng& rng) {
  const long N = cfg_.N;
  const double xlo = cfg_.periodic_x ? -cfg_.Lx / 2 : x_lo_,
               width = cfg_.periodic_x ? cfg_.Lx : x_hi_ - x_lo_;
  auto put = [&](int i, double x, double y) {
    d_[i].x = x;
    d_[i].y = y;
    insert_in_cell(i);
  };
  // Random sequential insertion, checked on the cell grid; a lattice where it does not finish.
  bool ok = N * kPi / 4.0 / (cfg_.Lx * cfg_.Ly) < 0.45;
  long placed = 0;
  for (long attempts = 0; ok && placed < N; ++attempts) {
    if (attempts > 1000 * N + 1000) {
      ok = false;
      break;
    }
    const double x = xlo + width * rng.uniform(), y = cfg_.Ly * rng.uniform();
    const int cx = std::clamp(static_cast<int>((x + cfg_.Lx / 2) / cell_w_), 0, ncx_ - 1);
    const int cy = std::clamp(static_cast<int>(y / cell_h_), 0, ncy_ - 1);
    int* near = candidates_.data();
    const int count = gather_around(cx, cy, near);
    bool free = true;
    for (int s = 0; s < count && free; ++s) {
      const int j = near[s];
      double ddx = x - d_[j].x, ddy = y - d_[j].y;
      wrap_x(ddx);
      wrap_y(ddy);
      free = ddx * ddx + ddy * ddy >= 1.0;
    }
    if (free) put(static_cast<int>(placed++), x, y);
  }
  if (!ok) {
    std::fill(members_.begin(), members_.end(), -1);
    const int nx = static_cast<int>(std::ceil(std::sqrt(N * width / cfg_.Ly)));
    const int ny = static_cast<int>((N + nx - 1) / nx);
    const double sx = width / nx, sy = cfg_.Ly / ny;
    if (sx < kDiameter * (1 + 1e-9) || sy < kDiameter * (1 + 1e-9))
      throw InputError(fmt::format(
          "simulation: cannot place N = {} disks in {} x {} (lattice spacing {:.3f} x {:.3f} < 1)",
          N, width, cfg_.Ly, sx, sy));
    for (long i = 0; i < N; ++i)
      put(static_cast<int>(i), xlo + sx * (static_cast<double>(i % nx) + 0.5),
          sy * (static_cast<double>(i / nx) + 0.5));
  }
  // Maxwellian velocities, zero total momentum, rescaled to exactly N T.
  double px = 0, py = 0;
  for (long i = 0; i < N; ++i) {
    d_[i].vx = rng.normal();
    d_[i].vy = rng.normal();
    px += d_[i].vx;
    py += d_[i].vy;
  }
  double ke = 0;
  for (long i = 0; i < N; ++i) {
    if (N > 1) {
      d_[i].vx -= px / N;
      d_[i].vy -= py / N;
    }
    ke += 0.5 * (d_[i].vx * d_[i].vx + d_[i].vy * d_[i].vy);
  }
  const double scale = ke > 0 ? std::sqrt(cfg_.temperature * N / ke) : 0.0;
  for (long i = 0; i < N; ++i) {
    d_[i].vx *= scale;
    d_[i].vy *= scale;
  }
}

}  // namespace granflux
