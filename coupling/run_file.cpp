// /simulation and /checkpoint of the run file (see run_file.hpp).
#include "coupling/run_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/file_header.hpp"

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
    {"wall_energy_left", &TimeSeries::wall_left, "m v0^2", "energy delivered by the left wall so far"},
    {"wall_energy_right", &TimeSeries::wall_right, "m v0^2", "energy delivered by the right wall so far"},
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

void write_checkpoint(H5File& f, const Checkpoint& c) {
  using namespace run_paths;
  f.write(kEngineState, c.engine_state, "", "granflux engine state (see Engine::state)");
  if (c.has_measure) {
    const MeasureCheckpoint& m = c.measure;
    f.write(kDriftHistory, m.drift_history);
    f.write(kMeasureControl, {m.measuring ? 1.0 : 0.0, m.warmup_end, m.last_kinetic_integral, m.last_time});
    f.attr(kMeasure, "warmup_method", std::string(to_string(m.warmup_method)));
    if (m.measuring) f.write(kMeasureState, m.state);
  }
  f.attr(kCheckpoint, "time", c.time);
  f.attr(kCheckpoint, "collisions", c.collisions);
}

namespace {
// A checkpoint is read back only whole and finite: a poisoned one would run on as NaN.
std::vector<double> read_finite(const H5File& f, const std::string& path, const std::string& origin) {
  std::vector<double> v = f.read(path);
  for (size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw InputError(fmt::format("--resume {}: {} holds a non-finite value at index {}", origin, path, i));
  return v;
}
}  // namespace

Checkpoint read_checkpoint(const H5File& f, const std::string& origin) {
  using namespace run_paths;
  if (!f.exists(kEngineState))
    throw InputError(fmt::format("--resume {}: the file holds no /checkpoint group", origin));
  Checkpoint c;
  c.engine_state = read_finite(f, kEngineState, origin);
  c.time = f.read_attr_double(kCheckpoint, "time");
  c.collisions = static_cast<long>(f.read_attr_double(kCheckpoint, "collisions"));
  c.has_measure = f.exists(kMeasureControl);
  if (c.has_measure) {
    MeasureCheckpoint& m = c.measure;
    const std::vector<double> ctl = read_finite(f, kMeasureControl, origin);
    if (ctl.size() != 4)
      throw InputError(fmt::format("--resume {}: {} holds {} values (expected 4)", origin, kMeasureControl, ctl.size()));
    m.measuring = ctl[0] > 0, m.warmup_end = ctl[1], m.last_kinetic_integral = ctl[2], m.last_time = ctl[3];
    m.warmup_method = parse_choice<WarmupMethod>(
        f.read_attr_string(kMeasure, "warmup_method"),
        fmt::format("--resume {}: {} attribute warmup_method", origin, kMeasure));
    m.drift_history = read_finite(f, kDriftHistory, origin);
    if (m.measuring) m.state = read_finite(f, kMeasureState, origin);
  }
  return c;
}

void write_checkpoint_file(const std::string& path, const Scene& scene, const std::function<void(H5File&)>& body) {
  H5File f(path, H5File::Mode::Create);  // renamed into place only when complete: the previous one stays until then
  write_scene_and_program(f, scene);
  body(f);
  f.commit();
}

void write_series(H5File& f, const std::string& group, const TimeSeries& series, bool with_units) {
  for (const auto& s : kSeriesFields)
    f.write(group + "/" + s.name, series.*s.values, with_units ? s.units : "", with_units ? s.description : "");
}

TimeSeries read_series(const H5File& f, const std::string& group) {
  TimeSeries series;
  size_t n = 0;
  for (const auto& s : kSeriesFields) {
    series.*s.values = read_finite(f, group + "/" + s.name, f.path());
    if (s.values != &TimeSeries::time && (series.*s.values).size() != n)
      throw InputError(fmt::format("{}: {}/{} holds {} samples, {}/time {}", f.path(), group, s.name,
                                   (series.*s.values).size(), group, n));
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
