// /checkpoint of the run file (see checkpoint.hpp).
#include "coupling/runs/checkpoint.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/file_header.hpp"
#include "coupling/runs/run_paths.hpp"

namespace granflux {

void write_checkpoint(H5File& f, const Checkpoint& c) {
  using namespace run_paths;
  f.write(kEngineState, c.engine_state, "", "granflux engine state (see Engine::state)");
  if (c.has_measure) {
    const MeasureCheckpoint& m = c.measure;
    f.write(kDriftHistory, m.drift_history);
    f.write(kMeasureControl,
            {m.measuring ? 1.0 : 0.0, m.warmup_end, m.last_kinetic_integral, m.last_time});
    f.attr(kMeasure, "warmup_method", std::string(to_string(m.warmup_method)));
    if (m.measuring) f.write(kMeasureState, m.state);
  }
  f.attr(kCheckpoint, "time", c.time);
  f.attr(kCheckpoint, "collisions", c.collisions);
  f.attr(kCheckpoint, "intervals", c.intervals);
}

std::vector<double> read_finite(const H5File& f, const std::string& path,
                                const std::string& origin) {
  std::vector<double> v = f.read(path);
  for (size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw InputError(
          fmt::format("--resume {}: {} holds a non-finite value at index {}", origin, path, i));
  return v;
}

Checkpoint read_checkpoint(const H5File& f, const std::string& origin) {
  using namespace run_paths;
  if (!f.exists(kEngineState))
    throw InputError(fmt::format("--resume {}: the file holds no /checkpoint group", origin));
  Checkpoint c;
  c.engine_state = read_finite(f, kEngineState, origin);
  c.time = f.read_attr_double(kCheckpoint, "time");
  c.collisions = static_cast<long>(f.read_attr_double(kCheckpoint, "collisions"));
  if (f.has_attr(kCheckpoint, "intervals")) {
    const double k = f.read_attr_double(kCheckpoint, "intervals");
    if (!(k >= 0 && k <= 1e15 && k == std::floor(k)))
      throw InputError(fmt::format(
          "--resume {}: /checkpoint attribute intervals = {} (allowed: a whole number >= 0)",
          origin, k));
    c.intervals = static_cast<long>(k);
  }
  c.has_measure = f.exists(kMeasureControl);
  if (c.has_measure) {
    MeasureCheckpoint& m = c.measure;
    const std::vector<double> ctl = read_finite(f, kMeasureControl, origin);
    if (ctl.size() != 4)
      throw InputError(fmt::format("--resume {}: {} holds {} values (expected 4)", origin,
                                   kMeasureControl, ctl.size()));
    m.measuring = ctl[0] > 0, m.warmup_end = ctl[1], m.last_kinetic_integral = ctl[2],
    m.last_time = ctl[3];
    m.warmup_method = parse_choice<WarmupMethod>(
        f.read_attr_string(kMeasure, "warmup_method"),
        fmt::format("--resume {}: {} attribute warmup_method", origin, kMeasure));
    m.drift_history = read_finite(f, kDriftHistory, origin);
    if (m.measuring) m.state = read_finite(f, kMeasureState, origin);
  }
  return c;
}

void write_checkpoint_file(const std::string& path, const Scene& scene,
                           const std::function<void(H5File&)>& body) {
  H5File f(path, H5File::Mode::Create);  // renamed into place only when complete: the previous one
                                         // stays until then
  write_scene_and_program(f, scene);
  body(f);
  f.commit();
}

}  // namespace granflux
