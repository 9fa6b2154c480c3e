// Reading a run back (see run_data.hpp).
#include "coupling/run_data.hpp"

#include <fmt/format.h>

#include <sstream>

#include "core/error.hpp"
#include "core/h5file.hpp"
#include "coupling/run_setup.hpp"

namespace granflux {

namespace {
const char* const kOverrideMarker = "\n# --set overrides applied on top of the file:\n";

// The scene text without the echoed overrides, and the overrides as KEY=VALUE.
void split_echo(const std::string& echo, std::string& text, std::vector<std::string>& overrides) {
  const size_t at = echo.find(kOverrideMarker);
  text = echo.substr(0, at);
  if (at == std::string::npos) return;
  std::istringstream in(echo.substr(at + std::string(kOverrideMarker).size()));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# ", 0) != 0) continue;
    const size_t eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    overrides.push_back(line.substr(2, eq - 2) + "=" + line.substr(eq + 3));
  }
}
}  // namespace

RunData load_run(const std::string& path, const std::vector<std::string>& extra) {
  RunData r;
  r.path = path;
  H5File f(path, H5File::Mode::Read);
  if (!f.exists("/scene")) throw InputError(fmt::format("{}: not a granflux result file (no /scene)", path));
  if (!f.exists("/observables"))
    throw InputError(fmt::format("{}: the run measured no profiles (no /observables); simulate a scene with a "
                                 "[measure] table listing T, n, q_kin, q_int",
                                 path));
  if (!f.exists("/checkpoint/measure/state"))
    throw InputError(fmt::format("{}: the run holds no measurement blocks (/checkpoint/measure/state)", path));
  for (const auto& o : extra) {
    const std::string key = o.substr(0, o.find('='));
    if (key.rfind("closure.", 0) != 0 && key.rfind("solver.", 0) != 0 && key.rfind("boundary.", 0) != 0)
      throw InputError(fmt::format("--set {}: the scene would no longer be the one simulated in {} (only closure.*, "
                                   "solver.* and boundary.* may differ)",
                                   key, path));
  }
  std::string text;
  std::vector<std::string> overrides;
  split_echo(f.read_attr_string("/scene", "text"), text, overrides);
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  r.scene = parse_scene(text, path + ":/scene", overrides);
  if (!r.scene.measure.enabled)
    throw InputError(fmt::format("{}: its scene has no [measure] table, so the stored blocks cannot be read", path));
  r.measurement = std::make_shared<Measurement>(measurement_config(r.scene));
  r.measurement->restore(f.read("/checkpoint/measure/state"));
  if (r.measurement->blocks().blocks() < 2)
    throw InputError(fmt::format("{}: only {} measurement block(s); the run is too short for error bars", path,
                                 r.measurement->blocks().blocks()));
  r.profiles = analyse_measurement(*r.measurement, {symmetric_driving(r.scene), false, true});
  return r;
}

Observed observed_from(const MeasuredProfiles& p) {
  Observed o;
  o.grid = p.grid;
  o.f = p.accessible;
  auto take = [&](const char* name, std::vector<double>& v, std::vector<double>& e) {
    if (const MeasuredValue* m = p.profile(name))
      for (const auto& x : m->v) v.push_back(x.value), e.push_back(x.error);
  };
  take("T", o.T, o.T_err);
  take("n", o.n, o.n_err);
  take("q_x", o.q, o.q_err);
  take("zeta", o.zeta, o.zeta_err);
  take("p_xx", o.p, o.p_err);
  if (const MeasuredValue* m = p.global("T0")) o.T0 = m->v[0].value, o.T0_err = m->v[0].error;
  if (const MeasuredValue* m = p.global("pressure")) o.P = m->v[0].value, o.P_err = m->v[0].error;
  return o;
}

MeasuredProfiles profiles_without(const RunData& run, size_t b0, size_t b1) {
  Measurement m = *run.measurement;
  m.replace_blocks(run.measurement->blocks().without(b0, b1));
  return analyse_measurement(m, {symmetric_driving(run.scene), false, false});
}

}  // namespace granflux
