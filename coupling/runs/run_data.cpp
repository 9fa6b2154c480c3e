// A run read back from its file, and its measured profiles (see run_data.hpp).

#include "coupling/runs/run_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/file_header.hpp"
#include "coupling/runs/replica_file.hpp"
#include "coupling/runs/run_paths.hpp"
#include "coupling/runs/run_setup.hpp"
#include "particles/measurement.hpp"

namespace granflux {

namespace {
void check_theory_key(const std::string& key, const std::string& path) {
  {
    if (key.rfind("closure.", 0) != 0 && key.rfind("solver.", 0) != 0 &&
        key.rfind("boundary.", 0) != 0)
      throw InputError(fmt::format(
          "--set {}: the scene would no longer be the one simulated in {} (only closure.*, "
          "solver.* and boundary.* may differ)",
          key, path));
  }
}
}  // namespace

namespace {
// The stored /observables against the profiles recomputed from the blocks: the same stripes, one
// entry per stripe (or one per global), finite values, finite non-negative errors, whole block
// counts and 0/1 plateau flags. A reader of the file (h5py, a plot) would otherwise take a damaged
// one as true.
void check_observables(const H5File& f, const RunData& r) {
  const std::string g = run_paths::kObservables, path = r.path;
  auto refuse = [&](const std::string& d, const std::string& why) {
    throw InputError(fmt::format("{}: {} {} (the file is damaged)", path, d, why));
  };
  auto read = [&](const std::string& d, size_t n) {
    if (!f.exists(d)) refuse(d, "is missing");
    std::vector<double> v = f.read(d);
    if (v.size() != n)
      refuse(d, fmt::format("holds {} values, the stripes and blocks give {}", v.size(), n));
    for (size_t i = 0; i < n; ++i)
      if (!std::isfinite(v[i])) refuse(d, fmt::format("holds a non-finite value at entry {}", i));
    return v;
  };
  const StripeGrid& grid = r.profiles.grid;
  const size_t K = static_cast<size_t>(grid.size());
  read(g + "/stripes/edges", K + 1);
  const std::vector<double> centres = read(g + "/stripes/centres", K),
                            reach = read(g + "/stripes/accessible_fraction", K);
  for (size_t k = 0; k < K; ++k) {
    if (std::abs(centres[k] - grid.centre(static_cast<int>(k))) >
        1e-9 * (1 + std::abs(grid.centre(0))))
      refuse(g + "/stripes/centres", fmt::format("entry {} = {} is not the stripe centre {}", k,
                                                 centres[k], grid.centre(static_cast<int>(k))));
    if (!(reach[k] >= 0 && reach[k] <= 1))
      refuse(g + "/stripes/accessible_fraction", "is outside [0, 1]");
  }
  auto check_value = [&](const std::string& base, size_t n) {
    if (!f.exists(base)) return;
    read(base + "/value", n);
    for (double e : read(base + "/error", n))
      if (e < 0) refuse(base + "/error", fmt::format("holds a negative error {}", e));
    for (double b : read(base + "/blocks", n))
      if (b < 0 || b != std::floor(b))
        refuse(base + "/blocks", fmt::format("holds {} (allowed: whole numbers >= 0)", b));
    for (double c : read(base + "/converged", n))
      if (c != 0 && c != 1)
        refuse(base + "/converged", fmt::format("holds {} (allowed: 0 or 1)", c));
  };
  for (const MeasuredValue& v : r.profiles.profiles) check_value(g + "/" + v.name, v.v.size());
  for (const MeasuredValue& v : r.profiles.globals)
    check_value(g + "/global/" + v.name, v.v.size());
}
}  // namespace

Scene theory_scene(const RunData& run, const std::vector<SceneEdit>& edits) {
  for (const SceneEdit& e : edits) check_theory_key(e.key, run.path);
  return edited(run.scene, edits);
}

RunData load_run(const std::string& path, const std::vector<std::string>& extra) {
  RunData r;
  r.path = path;
  H5File f(path, H5File::Mode::Read);
  if (!f.exists(file_paths::kScene))
    throw InputError(fmt::format("{}: not a granflux result file (no /scene)", path));
  if (!f.exists(run_paths::kObservables))
    throw InputError(
        fmt::format("{}: the run measured no profiles (no /observables); simulate a scene with a "
                    "[measure] table listing T, n, q_kin, q_int",
                    path));
  const bool replicated = f.exists(replica_paths::kReplicas);
  if (!replicated && !f.exists(run_paths::kMeasureState))
    throw InputError(
        fmt::format("{}: the run holds no measurement blocks (/checkpoint/measure/state)", path));
  for (const auto& o : extra) check_theory_key(o.substr(0, o.find('=')), path);
  r.scene = read_scene(f, path, extra);
  if (!r.scene.measure.enabled)
    throw InputError(fmt::format(
        "{}: its scene has no [measure] table, so the stored blocks cannot be read", path));
  if (replicated) {
    r.measurement = read_pooled_measurement(f, r.scene);
  } else {
    r.measurement = std::make_shared<Measurement>(measurement_config(r.scene));
    const std::vector<double> state = f.read(run_paths::kMeasureState);
    for (double v : state)
      if (!std::isfinite(v))
        throw InputError(
            fmt::format("{}: {} holds a non-finite value (the stored blocks are damaged)", path,
                        run_paths::kMeasureState));
    r.measurement->restore(state);
  }
  if (r.measurement->blocks().blocks() < 2)
    throw InputError(
        fmt::format("{}: only {} measurement block(s); the run is too short for error bars", path,
                    r.measurement->blocks().blocks()));
  r.profiles = analyse_measurement(*r.measurement, {symmetric_driving(r.scene), false, true});
  for (const auto* group : {&r.profiles.profiles, &r.profiles.globals})
    for (const MeasuredValue& v : *group)
      for (size_t k = 0; k < v.v.size(); ++k)
        if (!std::isfinite(v.v[k].value) || !std::isfinite(v.v[k].error))
          throw InputError(
              fmt::format("{}: the measured {} is not finite at entry {} (the stored blocks are "
                          "damaged)",
                          path, v.name, k));
  check_observables(f, r);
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
  const MeasuredValue *xx = p.profile("T_xx"), *yy = p.profile("T_yy");
  if (xx && yy)
    for (size_t k = 0; k < xx->v.size(); ++k)
      o.anisotropy.push_back(yy->v[k].value > 0 ? xx->v[k].value / yy->v[k].value - 1
                                                : std::numeric_limits<double>::quiet_NaN());
  if (const MeasuredValue* m = p.global("T0")) o.T0 = m->v[0].value, o.T0_err = m->v[0].error;
  if (const MeasuredValue* m = p.global("pressure")) o.P = m->v[0].value, o.P_err = m->v[0].error;
  return o;
}

const std::vector<double>& Observed::field(size_t f) const {
  const std::vector<double>* v[] = {&T, &n, &q, &zeta, &p};
  return *v[f];
}
const std::vector<double>& Observed::field_err(size_t f) const {
  const std::vector<double>* v[] = {&T_err, &n_err, &q_err, &zeta_err, &p_err};
  return *v[f];
}

Observed observed_with_samples(const RunData& run, int groups) {
  Observed o = observed_from(run.profiles);
  o.samples = jackknife_samples(run, groups);
  return o;
}

MeasuredProfiles profiles_without(const RunData& run, size_t b0, size_t b1) {
  Measurement m = *run.measurement;
  m.replace_blocks(run.measurement->blocks().without(b0, b1));
  return analyse_measurement(m, {symmetric_driving(run.scene), false, false});
}

Observed observed_without_group(const RunData& run, int g, int groups) {
  const size_t nb = run.measurement->blocks().blocks(), G = static_cast<size_t>(groups),
               j = static_cast<size_t>(g);
  return observed_from(profiles_without(run, nb * j / G, nb * (j + 1) / G));
}

}  // namespace granflux
