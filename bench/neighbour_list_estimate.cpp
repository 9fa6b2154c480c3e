// Would another neighbour structure read fewer cache lines per collision than the engine's cell
// grid (cells of width 1, a crossing event at each cell edge)? Two are counted on the benchmark's
// sawtooth scene, sampled every 1/50 mean free time. Neighbour lists (Donev, Torquato & Stillinger,
// J. Comput. Phys. 202, 737 (2005)): each disk owns a box of half-width 1/2 + delta around its
// centre when its list was built, the list holds the disks whose boxes overlap (centres closer than
// 1 + 2 delta in x and in y), and leaving the box (the centre more than delta from the box's) is an
// event that rebuilds the list; there are no cell crossings. Cells of width 1 + 2h that a disk may
// overrun by h before it crosses: fewer back-and-forth crossings, more candidates; h = 0 is the
// engine's grid and checks the sampling against the engine's own crossing count.
// A sampled exit or crossing is counted once the centre is seen beyond the edge, so both are lower
// bounds. Lines per collision leave out the event disks' own records and the calendar; wherever
// there is a choice they take the cheapest case for the alternatives (4 grid lines per rebuild
// whatever the cell size, one line per list, no edits of other disks' lists).
// usage: bench_neighbour_list_estimate [N] [MEAN_FREE_TIMES]
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "particles/engine.hpp"
#include "throughput_scene.hpp"

using namespace granflux;

namespace {
struct Point {
  double x, y;
};
// Pairs of points closer than w in x and in y (y periodic over Ly), and per point the points in
// the 3 x 3 bins of width >= w around its bin (itself excluded); returns both as means per point.
struct Neighbours {
  double overlapping = 0, in_bins = 0;
};
Neighbours count_neighbours(const std::vector<Point>& p, double w, double Lx, double Ly) {
  const int nx = std::max(1, static_cast<int>(Lx / w)), ny = std::max(3, static_cast<int>(Ly / w));
  const double bw = Lx / nx, bh = Ly / ny;
  std::vector<std::vector<int>> bins(static_cast<size_t>(nx * ny));
  auto bx = [&](double x) { return std::clamp(static_cast<int>((x + Lx / 2) / bw), 0, nx - 1); };
  auto by = [&](double y) {
    const double yy = y - Ly * std::floor(y / Ly);
    return std::clamp(static_cast<int>(yy / bh), 0, ny - 1);
  };
  for (size_t i = 0; i < p.size(); ++i)
    bins[static_cast<size_t>(by(p[i].y) * nx + bx(p[i].x))].push_back(static_cast<int>(i));
  long overlapping = 0, in_bins = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const int cx = bx(p[i].x), cy = by(p[i].y);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = cx + dx, y = (cy + dy + ny) % ny;
        if (x < 0 || x >= nx) continue;
        for (int j : bins[static_cast<size_t>(y * nx + x)]) {
          if (j == static_cast<int>(i)) continue;
          ++in_bins;
          double ry = p[i].y - p[static_cast<size_t>(j)].y;
          ry -= Ly * std::round(ry / Ly);
          if (std::abs(p[i].x - p[static_cast<size_t>(j)].x) < w && std::abs(ry) < w) ++overlapping;
        }
      }
  }
  const double n = static_cast<double>(p.size());
  return {static_cast<double>(overlapping) / n, static_cast<double>(in_bins) / n};
}
long positive(int argc, char** argv, int k, long fallback, long most, const char* name) {
  if (k >= argc) return fallback;
  char* end = nullptr;
  const long v = std::strtol(argv[k], &end, 10);
  if (*end != '\0' || v <= 0 || v > most) {
    fmt::print(
        stderr,
        "bench_neighbour_list_estimate: {} = '{}' is not allowed (an integer from 1 to {}; usage: "
        "bench_neighbour_list_estimate [N] [MEAN_FREE_TIMES])\n",
        name, argv[k], most);
    std::exit(2);
  }
  return v;
}
}  // namespace

// Samples the scene and prints the three tables.
int estimate(long N, long span) {
  const EngineConfig c = throughput_scene(N, false);
  Engine e(c);
  e.run(std::numeric_limits<double>::infinity(), 100 * N);
  const std::vector<double> deltas = {0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0};
  auto positions = [&] {
    std::vector<Point> p(static_cast<size_t>(N));
    for (long i = 0; i < N; ++i) p[static_cast<size_t>(i)] = {e.x(i), e.y(i)};
    return p;
  };
  std::vector<std::vector<Point>> centre(deltas.size(), positions());
  std::vector<long> exits(deltas.size(), 0);
  std::vector<double> listed(deltas.size(), 0), rebuild_candidates(deltas.size(), 0);
  // Cells of width 1 + 2h whose members may stray h beyond them before they cross (h = 0: the
  // engine's grid, which checks the sampling against the engine's own crossing count).
  const std::vector<double> margins = {0.0, 0.05, 0.1, 0.2};
  auto cell_of = [&](double v, double w) { return std::floor(v / w); };
  std::vector<std::vector<Point>> home(margins.size(), positions());
  for (size_t k = 0; k < margins.size(); ++k)
    for (Point& q : home[k])
      q = {cell_of(q.x, 1 + 2 * margins[k]), cell_of(q.y, 1 + 2 * margins[k])};
  std::vector<long> crossed(margins.size(), 0);
  std::vector<double> margin_candidates(margins.size(), 0);
  const EngineTotals t0 = e.totals();
  const double dt = e.mean_free_time() / 50;
  const int samples = static_cast<int>(span * 50), every = 25;
  int counted = 0;
  for (int s = 1; s <= samples; ++s) {
    e.run(e.time() + dt, std::numeric_limits<long>::max());
    const std::vector<Point> p = positions();
    for (size_t k = 0; k < deltas.size(); ++k)
      for (size_t i = 0; i < p.size(); ++i) {
        double ry = p[i].y - centre[k][i].y;
        ry -= c.Ly * std::round(ry / c.Ly);
        if (std::max(std::abs(p[i].x - centre[k][i].x), std::abs(ry)) > deltas[k]) {
          ++exits[k];
          centre[k][i] = p[i];
        }
      }
    for (size_t k = 0; k < margins.size(); ++k) {
      const double h = margins[k], w = 1 + 2 * h;
      for (size_t i = 0; i < p.size(); ++i) {
        Point& q = home[k][i];
        const double lo_x = q.x * w - h, hi_x = (q.x + 1) * w + h;
        const double lo_y = q.y * w - h, hi_y = (q.y + 1) * w + h;
        // y unwrapped: the engine's positions stay in [0, Ly), so a wrap is a jump of Ly.
        double y = p[i].y;
        if (y - hi_y > c.Ly / 2) y -= c.Ly;
        if (lo_y - y > c.Ly / 2) y += c.Ly;
        const int steps = (p[i].x < lo_x || p[i].x >= hi_x) + (y < lo_y || y >= hi_y);
        if (steps == 0) continue;
        crossed[k] += steps;
        q = {cell_of(p[i].x, w), cell_of(p[i].y, w)};
      }
    }
    if (s % every) continue;
    ++counted;
    for (size_t k = 0; k < margins.size(); ++k)
      margin_candidates[k] += count_neighbours(p, 1 + 2 * margins[k], c.Lx, c.Ly).in_bins;
    for (size_t k = 0; k < deltas.size(); ++k) {
      const Neighbours nb = count_neighbours(centre[k], 1 + 2 * deltas[k], c.Lx, c.Ly);
      listed[k] += nb.overlapping;
      rebuild_candidates[k] += nb.in_bins;
    }
  }
  const EngineTotals& t = e.totals();
  const double coll = static_cast<double>(t.collisions - t0.collisions);
  const double crossings =
      static_cast<double>((t.events - t0.events) - (t.stale_events - t0.stale_events) -
                          (t.wall_hits[0] - t0.wall_hits[0]) - (t.wall_hits[1] - t0.wall_hits[1])) -
      coll;
  // Cell grid and margin cells alike: two predictions of 4 grid lines and C records, a crossing 2
  // grid lines and a third of the candidates. The grid's candidates are those of margin h = 0.
  const auto grid_lines = [](double C, double X) { return 2 * (4 + C) + X * (2 + C / 3); };
  const double X = crossings / coll, cg = margin_candidates[0] / counted;
  // Lines per collision, event disks' own records and the calendar left out on both sides. Lists:
  // two predictions of 1 list line and k records; an exit rebuilds from 4 grid lines and its
  // candidates and writes its list (the lists it enters and leaves not counted).
  fmt::print("# N = {}, {} mean free times after 100 collisions per disk: {:.0f} collisions\n", N,
             span, coll);
  fmt::print(
      "# cell grid: {:.3f} crossings and {:.2f} candidates per prediction -> {:.1f} lines per "
      "collision\n",
      X, cg, grid_lines(cg, X));
  fmt::print("{:>6} {:>14} {:>12} {:>18} {:>16}\n", "delta", "exits/coll", "list length",
             "rebuild candidates", "lines/coll");
  for (size_t k = 0; k < deltas.size(); ++k) {
    const double E = static_cast<double>(exits[k]) / coll, L = listed[k] / counted,
                 C = rebuild_candidates[k] / counted;
    fmt::print("{:6.2f} {:14.3f} {:12.2f} {:18.2f} {:16.1f}\n", deltas[k], E, L, C,
               2 * (1 + L) + E * (4 + C + 1));
  }
  fmt::print("{:>6} {:>14} {:>12} {:>16}\n", "margin", "crossings/coll", "candidates",
             "lines/coll");
  for (size_t k = 0; k < margins.size(); ++k) {
    const double Xh = static_cast<double>(crossed[k]) / coll, Ch = margin_candidates[k] / counted;
    fmt::print("{:6.2f} {:14.3f} {:12.2f} {:16.1f}\n", margins[k], Xh, Ch, grid_lines(Ch, Xh));
  }
  return 0;
}

int main(int argc, char** argv) {
  const long N = positive(argc, argv, 1, 4096, 1L << 22, "N"),
             span = positive(argc, argv, 2, 40, 10000, "MEAN_FREE_TIMES");
  if (argc > 3) {
    fmt::print(stderr,
               "bench_neighbour_list_estimate: '{}' is not allowed (at most two arguments)\n",
               argv[3]);
    return 2;
  }
  try {
    return estimate(N, span);
  } catch (const std::exception& ex) {
    fmt::print(stderr, "bench_neighbour_list_estimate: {}\n", ex.what());
    return 1;
  }
}
