// Particle snapshots (simulation.snapshot_every > 0): positions and velocities of every disk at the
// first sample boundary at or after each multiple of snapshot_every, written in the H5MD 1.1 layout
// (/h5md, /particles/all/{box, position, velocity} with step, time, value) into the run file or
// into simulation.snapshot_file. Ref.: de Buyl, Colberg, Höfling, Comput. Phys. Commun. 185, 1546
// (2014).
#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "core/file_header.hpp"
#include "coupling/runs/run_observer.hpp"
#include "coupling/runs/run_paths.hpp"
#include "granflux/version.hpp"
#include "particles/engine.hpp"

namespace granflux {

namespace {

class SnapshotObserver final : public RunObserver {
 public:
  SnapshotObserver(const Scene& s, long N)
      : scene_(s), every_(s.simulation.snapshot_every), N_(N) {}
  std::string name() const override { return "snapshots"; }

  void sample(const Engine& e) override {
    if (e.time() < next_) return;
    time_.push_back(e.time());
    step_.push_back(e.totals().collisions);
    for (long i = 0; i < N_; ++i) {
      position_.push_back(e.x(i)), position_.push_back(e.y(i));
      velocity_.push_back(e.vx(i)), velocity_.push_back(e.vy(i));
    }
    next_ = (std::floor(e.time() / every_) + 1.0) * every_;
  }

  void checkpoint(H5File& f) const override {
    const std::string g = run_paths::kCheckpointSnapshots;
    f.write(g + "/time", time_);
    f.write(g + "/step", std::vector<double>(step_.begin(), step_.end()));
    f.write(g + "/position", position_);
    f.write(g + "/velocity", velocity_);
    f.attr(g, "next", next_);
  }

  void restore(const H5File& f, const std::string& origin) override {
    const std::string g = run_paths::kCheckpointSnapshots;
    if (!f.exists(g + "/time"))
      throw InputError(fmt::format(
          "--resume {}: the run took no snapshots, but the scene asks for them", origin));
    time_ = f.read(g + "/time");
    const std::vector<double> step = f.read(g + "/step");
    position_ = f.read(g + "/position"), velocity_ = f.read(g + "/velocity");
    const size_t frames = time_.size(), values = frames * 2 * static_cast<size_t>(N_);
    if (step.size() != frames || position_.size() != values || velocity_.size() != values)
      throw InputError(fmt::format("--resume {}: {} does not hold {} whole snapshots of {} disks",
                                   origin, g, frames, N_));
    step_.assign(step.begin(), step.end());
    next_ = f.read_attr_double(g, "next");
  }

  void write(H5File& run_file) const override {
    if (scene_.simulation.snapshot_file.empty()) {
      write_h5md(run_file);
      return;
    }
    H5File f(scene_.simulation.snapshot_file, H5File::Mode::Create);
    write_scene_and_program(f, scene_);
    write_h5md(f);
    f.commit();
    run_file.attr(run_paths::kSimulation, "snapshot_file", scene_.simulation.snapshot_file);
  }

 private:
  void write_h5md(H5File& f) const {
    using namespace run_paths;
    f.group(kH5md);
    f.attr(kH5md, "version", std::vector<long>{1, 1});
    f.group(std::string(kH5md) + "/author");
    f.attr(std::string(kH5md) + "/author", "name", std::string("granflux"));
    f.group(std::string(kH5md) + "/creator");
    f.attr(std::string(kH5md) + "/creator", "name", std::string("granflux"));
    f.attr(std::string(kH5md) + "/creator", "version", std::string(kVersion));
    const std::string box = std::string(kParticles) + "/box";
    f.group(box);
    f.attr(box, "dimension", 2L);
    const bool periodic_x = scene_.left.kind == WallKind::Periodic;
    f.attr(box, "boundary", std::vector<std::string>{periodic_x ? "periodic" : "none", "periodic"});
    f.write(box + "/edges", {scene_.Lx, scene_.Ly}, "a");
    f.attr(
        box, "origin",
        std::string("x in [-Lx/2, Lx/2] (centres between walls: |x| <= (Lx - a)/2), y in [0, Ly)"));
    const size_t frames = time_.size(), n = static_cast<size_t>(N_);
    for (const auto& [element, data, units] :
         {std::tuple{"position", &position_, "a"}, {"velocity", &velocity_, "v0"}}) {
      const std::string g = std::string(kParticles) + "/" + element;
      f.write_integers(g + "/step", step_);
      f.attr(g + "/step", "description", std::string("disk-disk collisions so far"));
      f.write(g + "/time", time_, "a / v0");
      f.write_array(g + "/value", *data, {frames, n, 2}, units);
    }
  }

  Scene scene_;
  double every_, next_ = 0.0;
  long N_;
  std::vector<double> time_, position_, velocity_;
  std::vector<long> step_;
};

}  // namespace

std::unique_ptr<RunObserver> make_snapshots_observer(const Scene& scene, const Engine& e) {
  if (!(scene.simulation.snapshot_every > 0))
    return nullptr;  // a scene without snapshots pays nothing
  return std::make_unique<SnapshotObserver>(scene, e.size());
}

}  // namespace granflux
