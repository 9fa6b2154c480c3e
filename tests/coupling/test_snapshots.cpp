// Snapshots hold the engine's state at their times bit for bit, at the first sample boundary at or
// after each multiple of snapshot_every; a scene without them has no snapshot observer at all.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "coupling/runs/simulation_run.hpp"
#include "particles/engine.hpp"

using namespace granflux;

namespace {
Scene scene(double every) {
  return parse_scene(R"([system]
N = 64
Lx = 10.0
Ly = 10.0
alpha = 0.9
[simulation]
collisions = 1000000000
time = 60.0
sample_interval = 2.0
)",
                     "snapshots", {"simulation.snapshot_every=" + std::to_string(every)});
}
std::vector<double> read_all(const std::string& file, const std::string& path) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT),
              d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  const hid_t s = H5Dget_space(d);
  std::vector<double> v(static_cast<size_t>(H5Sget_simple_extent_npoints(s)));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s), H5Dclose(d), H5Fclose(f);
  return v;
}
}  // namespace

TEST(Snapshots, HoldTheEngineStateAtTheirTimesBitForBit) {
  const double every = 7.3;
  SimulationRun run(scene(every));
  std::vector<double> times, pos, vel;
  double next = 0.0;
  auto record = [&](const Engine& e) {  // the rule, written again here
    if (e.time() < next) return;
    times.push_back(e.time());
    for (long i = 0; i < e.size(); ++i)
      pos.push_back(e.x(i)), pos.push_back(e.y(i)), vel.push_back(e.vx(i)), vel.push_back(e.vy(i));
    next = (std::floor(e.time() / every) + 1.0) * every;
  };
  record(run.engine());
  while (run.step()) record(run.engine());
  record(run.engine());
  const std::string file =
      (std::filesystem::temp_directory_path() / "granflux_test_snapshots.h5").string();
  run.write(file, run.result());
  EXPECT_EQ(read_all(file, "/particles/all/position/time"), times);
  EXPECT_EQ(read_all(file, "/particles/all/position/value"), pos);
  EXPECT_EQ(read_all(file, "/particles/all/velocity/value"), vel);
  EXPECT_GE(times.size(), 8u);  // 60 / 7.3 intervals, at boundaries of 2
  std::filesystem::remove(file);
}

TEST(Snapshots, ASceneWithoutThemHasNoObserver) {
  SimulationRun with(scene(5.0)), without(scene(0.0));
  auto named = [](const SimulationRun& r) {
    for (const auto& o : r.observers())
      if (o->name() == "snapshots") return true;
    return false;
  };
  EXPECT_TRUE(named(with));
  EXPECT_FALSE(named(without));
}
