// Reading the H5MD snapshots of a run back (see snapshot_file.hpp).
#include "coupling/runs/snapshot_file.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "core/file_header.hpp"
#include "coupling/runs/run_paths.hpp"

namespace granflux {

size_t SnapshotSeries::frame_at(double t) const {
  size_t best = 0;
  for (size_t k = 1; k < time.size(); ++k)
    if (std::abs(time[k] - t) < std::abs(time[best] - t)) best = k;
  return best;
}

SnapshotSeries read_snapshots(const std::string& path) {
  SnapshotSeries s;
  std::string file = path;
  {
    const H5File run(path, H5File::Mode::Read);
    if (!run.exists(run_paths::kH5md)) {
      if (!run.has_attr(run_paths::kSimulation, "snapshot_file"))
        throw InputError(
            fmt::format("{}: the run took no snapshots (set simulation.snapshot_every > 0)", path));
      file = run.read_attr_string(run_paths::kSimulation, "snapshot_file");
    }
  }
  s.path = file;
  const H5File f(file, H5File::Mode::Read);
  if (!f.exists(run_paths::kH5md) ||
      !f.exists(std::string(run_paths::kParticles) + "/position/value"))
    throw InputError(fmt::format("{}: no H5MD snapshots (/h5md, /particles/all/position)", file));
  const std::string pos = std::string(run_paths::kParticles) + "/position",
                    vel = std::string(run_paths::kParticles) + "/velocity";
  s.time = f.read(pos + "/time");
  const std::vector<size_t> ps = f.shape(pos + "/value"), vs = f.shape(vel + "/value");
  if (ps.size() != 3 || ps[2] != 2 || ps[0] != s.time.size() || vs != ps || s.time.empty())
    throw InputError(
        fmt::format("{}: {}/value and {}/value must be (frames, disks, 2) with one time per frame",
                    file, pos, vel));
  for (size_t k = 0; k < s.time.size(); ++k)
    if (!std::isfinite(s.time[k]) || (k > 0 && s.time[k] < s.time[k - 1]))
      throw InputError(fmt::format("{}: {}/time entry {} = {} (allowed: finite and non-decreasing)",
                                   file, pos, k, s.time[k]));
  s.disks = ps[1];
  const std::vector<double> edges = f.read(std::string(run_paths::kParticles) + "/box/edges");
  if (edges.size() != 2 || !(edges[0] > 0) || !(edges[1] > 0))
    throw InputError(fmt::format("{}: /particles/all/box/edges must hold Lx and Ly", file));
  s.Lx = edges[0], s.Ly = edges[1];
  const Scene scene = read_scene(f, file);
  s.left_wall = to_string(scene.left.kind), s.right_wall = to_string(scene.right.kind);
  return s;
}

}  // namespace granflux
