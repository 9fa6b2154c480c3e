// The particle snapshots of a run (H5MD 1.1 layout), read back for `granflux snapshot` and checked.
#pragma once
#include <string>
#include <vector>

namespace granflux {

// The snapshots of a run file (or of its simulation.snapshot_file): their times, the number of
// disks and the box, checked against the H5MD layout (InputError naming the path when it does not
// hold).
struct SnapshotSeries {
  std::string path;
  std::vector<double> time;
  size_t disks = 0;
  double Lx = 0, Ly = 0;
  std::string left_wall, right_wall;  // wall kinds of the run's scene
  size_t frame_at(double t) const;    // the snapshot nearest to time t
};
SnapshotSeries read_snapshots(const std::string& path);

}  // namespace granflux
