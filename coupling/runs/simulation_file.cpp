// /simulation of the run file (see simulation_file.hpp).
#include "coupling/runs/simulation_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/file_header.hpp"
#include "coupling/runs/checkpoint.hpp"
#include "coupling/runs/run_paths.hpp"
#include "particles/engine.hpp"

namespace granflux {

namespace {
struct SeriesField {
  const char* name;
  std::vector<double> TimeSeries::*values;
  const char* units;
  const char* description;
};
constexpr SeriesField kSeriesFields[] = {
    {"time", &TimeSeries::time, "a / v0", ""},
    {"kinetic_energy_per_particle", &TimeSeries::ke, "m v0^2", ""},
    {"collisions", &TimeSeries::collisions, "1", ""},
    {"wall_energy_left", &TimeSeries::wall_left, "m v0^2",
     "energy delivered by the left wall so far"},
    {"wall_energy_right", &TimeSeries::wall_right, "m v0^2",
     "energy delivered by the right wall so far"},
    {"collisional_loss", &TimeSeries::loss, "m v0^2", "energy lost in collisions so far"},
    {"momentum_x", &TimeSeries::px, "m v0", ""},
    {"momentum_y", &TimeSeries::py, "m v0", ""},
};
}  // namespace

void TimeSeries::sample(const Engine& e) {
  const auto& t = e.totals();
  double x, y;
  e.momentum(x, y);
  time.push_back(e.time());
  ke.push_back(e.kinetic_energy() / e.size());
  collisions.push_back(static_cast<double>(t.collisions));
  wall_left.push_back(t.wall_energy[0]);
  wall_right.push_back(t.wall_energy[1]);
  loss.push_back(t.collision_loss);
  px.push_back(x);
  py.push_back(y);
}

void write_series(H5File& f, const std::string& group, const TimeSeries& series, bool with_units) {
  for (const auto& s : kSeriesFields)
    f.write(group + "/" + s.name, series.*s.values, with_units ? s.units : "",
            with_units ? s.description : "");
}

TimeSeries read_series(const H5File& f, const std::string& group) {
  TimeSeries series;
  size_t n = 0;
  for (const auto& s : kSeriesFields) {
    series.*s.values = read_finite(f, group + "/" + s.name, f.path());
    if (s.values != &TimeSeries::time && (series.*s.values).size() != n)
      throw InputError(fmt::format("{}: {}/{} holds {} samples, {}/time {}", f.path(), group,
                                   s.name, (series.*s.values).size(), group, n));
    n = series.time.size();
  }
  return series;
}

void write_simulation(H5File& f, const ResultRecord& summary) {
  using namespace run_paths;
  f.group(kSimulation);
  f.attr(kSimulation, "summary", summary.json().dump());
  summary.write_attributes(f, kSimulation);
}

}  // namespace granflux
