// /observables of the run file, and the run read back from it (see run_file.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/file_header.hpp"
#include "coupling/run_file.hpp"
#include "coupling/run_setup.hpp"

namespace granflux {

namespace {
void write_value(H5File& f, const std::string& g, const MeasuredValue& v) {
  std::vector<double> val, err, blocks, conv;
  for (const auto& e : v.v) {
    val.push_back(e.value), err.push_back(e.error), blocks.push_back(e.blocks), conv.push_back(e.converged ? 1 : 0);
  }
  f.write(g + "/value", val, v.units, v.description);
  f.write(g + "/error", err, v.units, "one standard error, block averaging");
  f.write(g + "/blocks", blocks, "1", "blocks at the level the error was read from");
  f.write(g + "/converged", conv, "1", "1 where the blocking curve reached a plateau");
  f.attr(g, "units", v.units);
  f.attr(g, "description", v.description);
}
}  // namespace

std::vector<std::string> requested_profiles(const MeasureSpec& m) {
  std::vector<std::string> out;
  auto add = [&](const std::string& name) {
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  };
  for (const StripeObserverInfo& o : kStripeObservers) {
    if (!m.wants(o.id)) continue;
    std::istringstream in(o.profiles);
    for (std::string name; in >> name;) add(name);
    if (o.id == StripeObserver::CollisionalFlux && m.wants(StripeObserver::KineticFlux)) add("q_x");
  }
  return out;
}

void write_observables(H5File& f, const MeasuredProfiles& p, const MeasureSpec& spec, const WarmupInfo& w) {
  const std::string g = run_paths::kObservables;
  std::vector<double> edges, centres;
  for (int k = 0; k <= p.grid.size(); ++k) edges.push_back(p.grid.edge(k));
  for (int k = 0; k < p.grid.size(); ++k) centres.push_back(p.grid.centre(k));
  f.write(g + "/stripes/edges", edges, "a");
  f.write(g + "/stripes/centres", centres, "a");
  f.write(g + "/stripes/accessible_fraction", p.accessible, "1", "fraction of the stripe that disk centres reach");
  f.attr(g, "stripes", static_cast<long>(p.grid.size()));
  f.attr(g, "stripe_width", p.grid.width());
  f.attr(g, "duration", p.duration);
  f.attr(g, "blocks", static_cast<long>(p.blocks));
  f.attr(g, "sample_intervals_per_block", static_cast<long>(p.fine_blocks_per_block));
  f.attr(g, "warmup_method", std::string(to_string(w.method)));
  f.attr(g, "warmup_duration", w.duration);
  f.attr(g, "unconverged_error_bars", static_cast<long>(p.unconverged));
  f.attr(g, "normalisation",
         "per stripe area dx*Ly and elapsed time; exact time averages over free flights; collisional parts "
         "spread along the segment between the centres (paper Eqs. 4-5); q_x = -kappa dT/dx - mu dn/dx sign "
         "convention (docs/design.md §1)");
  for (const auto& name : requested_profiles(spec))
    if (const MeasuredValue* v = p.profile(name)) write_value(f, g + "/" + name, *v);
  for (const auto& v : p.globals) write_value(f, g + "/global/" + v.name, v);
  if (!p.histograms.empty()) {
    f.write(g + "/histograms/edges", p.histogram_edges, "v0");
    for (const auto& v : p.histograms) write_value(f, g + "/histograms/" + v.name, v);
  }
  for (const auto& c : p.checks) {
    const std::string cg = g + "/checks/" + c.name;
    std::vector<double> r, e, z;
    for (const auto& x : c.residual) {
      r.push_back(x.value), e.push_back(x.error);
      z.push_back(x.error > 0 ? x.value / x.error : 0.0);
    }
    f.write(cg + "/residual", r);
    f.write(cg + "/error", e);
    f.write(cg + "/z", z, "1");
    if (!c.where.empty()) f.write(cg + "/x", c.where, "a");
    f.attr(cg, "description", c.description);
    f.attr(cg, "max_abs_z", c.max_abs_z);
    f.attr(cg, "chi2_per_dof", c.chi2_per_dof);
    f.attr(cg, "dof", static_cast<long>(c.dof));
    if (c.exact) f.attr(cg, "relative_residual", c.relative);
    f.attr(cg, "pass", static_cast<long>(c.pass ? 1 : 0));
  }
}

std::string measurement_table(const MeasuredProfiles& p, const WarmupInfo& w) {
  std::string out = fmt::format(
      "measurement: {} stripes of dx = {:.4g}, {:.6g} time units in {} blocks ({} sample intervals "
      "each); "
      "warm-up {:.6g} ({})\n",
      p.grid.size(), p.grid.width(), p.duration, p.blocks, p.fine_blocks_per_block, w.duration,
      to_string(w.method));
  auto row = [&](const char* label, const char* name) {
    if (const MeasuredValue* v = p.global(name))
      out += fmt::format("  {:<24} {:>12.6g} ± {:.2g}\n", label, v->v[0].value, v->v[0].error);
  };
  row("T0", "T0");
  row("pressure p_xx", "pressure");
  row("wall power left", "wall_power_left");
  row("wall power right", "wall_power_right");
  row("wall force left", "wall_force_left");
  row("wall force right", "wall_force_right");
  row("dissipation (per length)", "loss_rate");
  row("q_x, outer quarters", "q_outer");
  for (const auto& c : p.checks) {
    if (c.exact)
      out += fmt::format("  check {:<22} relative residual {:.2e}  {}\n", c.name, c.relative, c.pass ? "PASS" : "FAIL");
    else
      out += fmt::format("  check {:<22} max|z| = {:5.2f}  chi2/dof = {:5.2f} ({} dof)  {}\n", c.name, c.max_abs_z,
                 c.chi2_per_dof, c.dof, c.pass ? "PASS" : "FAIL");
  }
  if (p.unconverged > 0)
    out += fmt::format("  note: {} error bars found no plateau in the blocking analysis (run longer)\n", p.unconverged);
  return out;
}

namespace {
void check_theory_key(const std::string& key, const std::string& path) {
  {
    if (key.rfind("closure.", 0) != 0 && key.rfind("solver.", 0) != 0 && key.rfind("boundary.", 0) != 0)
      throw InputError(fmt::format("--set {}: the scene would no longer be the one simulated in {} (only closure.*, "
                                   "solver.* and boundary.* may differ)",
                                   key, path));
  }
}
}  // namespace

namespace {
// The stored /observables against the profiles recomputed from the blocks: the same stripes, one
// entry per stripe (or one per global), finite values, finite non-negative errors, whole block counts
// and 0/1 plateau flags. A reader of the file (h5py, a plot) would otherwise take a damaged one as true.
void check_observables(const H5File& f, const RunData& r) {
  const std::string g = run_paths::kObservables, path = r.path;
  auto refuse = [&](const std::string& d, const std::string& why) {
    throw InputError(fmt::format("{}: {} {} (the file is damaged)", path, d, why));
  };
  auto read = [&](const std::string& d, size_t n) {
    if (!f.exists(d)) refuse(d, "is missing");
    std::vector<double> v = f.read(d);
    if (v.size() != n) refuse(d, fmt::format("holds {} values, the stripes and blocks give {}", v.size(), n));
    for (size_t i = 0; i < n; ++i)
      if (!std::isfinite(v[i])) refuse(d, fmt::format("holds a non-finite value at entry {}", i));
    return v;
  };
  const StripeGrid& grid = r.profiles.grid;
  const size_t K = static_cast<size_t>(grid.size());
  read(g + "/stripes/edges", K + 1);
  const std::vector<double> centres = read(g + "/stripes/centres", K), reach = read(g + "/stripes/accessible_fraction", K);
  for (size_t k = 0; k < K; ++k) {
    if (std::abs(centres[k] - grid.centre(static_cast<int>(k))) > 1e-9 * (1 + std::abs(grid.centre(0))))
      refuse(g + "/stripes/centres", fmt::format("entry {} = {} is not the stripe centre {}", k, centres[k],
                                                 grid.centre(static_cast<int>(k))));
    if (!(reach[k] >= 0 && reach[k] <= 1)) refuse(g + "/stripes/accessible_fraction", "is outside [0, 1]");
  }
  auto check_value = [&](const std::string& base, size_t n) {
    if (!f.exists(base)) return;
    read(base + "/value", n);
    for (double e : read(base + "/error", n))
      if (e < 0) refuse(base + "/error", fmt::format("holds a negative error {}", e));
    for (double b : read(base + "/blocks", n))
      if (b < 0 || b != std::floor(b)) refuse(base + "/blocks", fmt::format("holds {} (allowed: whole numbers >= 0)", b));
    for (double c : read(base + "/converged", n))
      if (c != 0 && c != 1) refuse(base + "/converged", fmt::format("holds {} (allowed: 0 or 1)", c));
  };
  for (const MeasuredValue& v : r.profiles.profiles) check_value(g + "/" + v.name, v.v.size());
  for (const MeasuredValue& v : r.profiles.globals) check_value(g + "/global/" + v.name, v.v.size());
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
  if (!f.exists(file_paths::kScene)) throw InputError(fmt::format("{}: not a granflux result file (no /scene)", path));
  if (!f.exists(run_paths::kObservables))
    throw InputError(fmt::format("{}: the run measured no profiles (no /observables); simulate a scene with a "
                                 "[measure] table listing T, n, q_kin, q_int",
                                 path));
  if (!f.exists(run_paths::kMeasureState))
    throw InputError(fmt::format("{}: the run holds no measurement blocks (/checkpoint/measure/state)", path));
  for (const auto& o : extra) check_theory_key(o.substr(0, o.find('=')), path);
  r.scene = read_scene(f, path, extra);
  if (!r.scene.measure.enabled)
    throw InputError(fmt::format("{}: its scene has no [measure] table, so the stored blocks cannot be read", path));
  r.measurement = std::make_shared<Measurement>(measurement_config(r.scene));
  const std::vector<double> state = f.read(run_paths::kMeasureState);
  for (double v : state)
    if (!std::isfinite(v))
      throw InputError(fmt::format("{}: {} holds a non-finite value (the stored blocks are damaged)", path,
                                   run_paths::kMeasureState));
  r.measurement->restore(state);
  if (r.measurement->blocks().blocks() < 2)
    throw InputError(fmt::format("{}: only {} measurement block(s); the run is too short for error bars", path,
                                 r.measurement->blocks().blocks()));
  r.profiles = analyse_measurement(*r.measurement, {symmetric_driving(r.scene), false, true});
  for (const auto* group : {&r.profiles.profiles, &r.profiles.globals})
    for (const MeasuredValue& v : *group)
      for (size_t k = 0; k < v.v.size(); ++k)
        if (!std::isfinite(v.v[k].value) || !std::isfinite(v.v[k].error))
          throw InputError(fmt::format("{}: the measured {} is not finite at entry {} (the stored blocks are "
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
  const size_t nb = run.measurement->blocks().blocks(), G = static_cast<size_t>(groups), j = static_cast<size_t>(g);
  return observed_from(profiles_without(run, nb * j / G, nb * (j + 1) / G));
}

}  // namespace granflux
