// The global time series of every run: time, kinetic energy per disk, collisions, the energy each
// wall has delivered and the collisions have lost so far, and the total momentum, at every sample
// boundary
// (/simulation/timeseries; /checkpoint/series).
#include "coupling/runs/run_observer.hpp"
#include "coupling/runs/run_paths.hpp"
#include "coupling/runs/simulation_file.hpp"

namespace granflux {

namespace {
class TimeSeriesObserver final : public RunObserver {
 public:
  std::string name() const override { return "timeseries"; }
  void sample(const Engine& e) override { series_.sample(e); }
  void checkpoint(H5File& f) const override {
    write_series(f, run_paths::kCheckpointSeries, series_, false);
  }
  void restore(const H5File& f, const std::string&) override {
    series_ = read_series(f, run_paths::kCheckpointSeries);
  }
  void write(H5File& f) const override { write_series(f, run_paths::kTimeseries, series_, true); }

 private:
  TimeSeries series_;
};
}  // namespace

std::unique_ptr<RunObserver> make_timeseries_observer(const Scene&, const Engine&) {
  return std::make_unique<TimeSeriesObserver>();
}

}  // namespace granflux
