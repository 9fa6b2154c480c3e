// Parameter sweeps (docs/design.md §7): a grid (the product of value lists) or an explicit list of
// points, each a set of typed edits of one base scene, run as simulation and/or theory. Bookkeeping
// is one directory per point whose `done` file is written last (atomically), so a finished point is
// never recomputed and an interrupted sweep continues where it stopped. Points run on a thread pool
// here, or on MPI ranks (sweep_ranks.hpp); each point is deterministic, so both give the same bits.
#pragma once
#include <atomic>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/scene_edit.hpp"

namespace granflux {

struct SweepPoint {
  int index = 0;
  std::string fingerprint;  // of the point's effective scene and what is run (set by check_points)
  std::vector<SceneEdit> edits;  // applied to the base scene as --set applies its assignments
  std::string label() const;     // "system.alpha=0.9 simulation.seed=2"
};

struct SweepSpec {
  std::string path, scene_path;
  bool simulate = false, solve = false;
  int threads = 0;  // 0: all cores
  std::string output, workdir;
  std::vector<std::string> keys;  // swept keys, in order
  std::vector<SweepPoint> points;
};

// Throws InputError naming the key for a malformed sweep file.
SweepSpec load_sweep(const std::string& path);
// Reads every point's scene (InputError naming the point when one is not valid) and fingerprints
// it: a finished point whose scene has changed since (an edited base scene or grid) counts as not
// done.
void check_points(SweepSpec& spec);

// Per point: its numbers (summary) for the gathered table.
using PointSummary = std::map<std::string, double>;
using PointRunner = std::function<PointSummary(const SweepPoint&, const std::string& dir)>;

std::string point_dir(const SweepSpec& s, int index);
bool point_done(const SweepSpec& s, int index);
// Runs one point and writes its `done` file (the summary as "name value" lines).
void run_point(const SweepSpec& s, const SweepPoint& p, const PointRunner& run);
PointSummary read_done(const SweepSpec& s, int index);

// Runs the points not yet done on `threads` workers (points are handed out one by one); stops early
// when *stop becomes true. Returns the number of points run now.
int run_on_pool(const SweepSpec& s, const PointRunner& run, int threads,
                const std::atomic<int>* stop,
                const std::function<void(int done, int total)>& progress);

// One point of a sweep: its scene solved into dir/solve.h5 and/or simulated into dir/run.h5 (with a
// checkpoint beside it); the summary holds the numbers of `solve --json` ("theory.*") and `simulate
// --json` ("sim.*"). A simulation that cannot go on is a finished point with sim.failed = 1 and its
// cause in dir/error.txt. A stop request (stop != 0) ends the simulation at a sample boundary and
// throws SweepInterrupted, so the point stays unfinished.
struct SweepInterrupted : std::runtime_error {
  SweepInterrupted() : std::runtime_error("interrupted") {}
};
PointSummary run_sweep_point(const SweepSpec& s, const SweepPoint& p, const std::string& dir,
                             const std::atomic<int>* stop);

// Gathers the finished points into s.output: /sweep (attributes), /points/point_NNNNN (each point's
// /continuum, /observables, /simulation) and /summary (the swept values and every reported number).
struct SweepTable {
  std::set<std::string> columns;
  std::vector<PointSummary> sums;  // one per point, in order
};
SweepTable gather_sweep(const SweepSpec& s);

}  // namespace granflux
