// Running one sweep point and gathering all of them (see sweep.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "coupling/runs/run_paths.hpp"
#include "coupling/sweeps/sweep.hpp"
#include "coupling/workflows.hpp"

namespace granflux {

namespace fs = std::filesystem;

namespace {
// The numbers of a summary record (booleans as 0/1), under a prefix.
void numbers(const ResultRecord& r, const std::string& prefix, PointSummary& out) {
  for (const auto& i : r.items())
    if (i.in_json &&
        (std::holds_alternative<double>(i.value) || std::holds_alternative<long>(i.value) ||
         std::holds_alternative<bool>(i.value)))
      out[prefix + i.name] = r.number(i.name);
}
}  // namespace

PointSummary run_sweep_point(const SweepSpec& spec, const SweepPoint& p, const std::string& dir,
                             const std::atomic<int>* stop) {
  const Scene scene = load_scene_with(spec.scene_path, p.edits);
  PointSummary sum;
  if (spec.solve) {
    const SteadySolution sol =
        solve_to_file(scene, (fs::path(dir) / "solve.h5").string(), {spec.scene_path});
    numbers(sol.summary(), "theory.", sum);
  }
  if (spec.simulate) {
    const std::string out = (fs::path(dir) / "run.h5").string();
    try {
      const SimulationResult r =
          simulate_to_file(scene, {out, {spec.scene_path}, "", false, 1},
                           [stop](const RunFunction& run) { run(stop, {}); });
      if (stop && *stop) throw SweepInterrupted();
      if (!r.failure.empty()) throw ComputeError(r.failure);
      numbers(r.summary, "sim.", sum);
      sum["sim.failed"] = 0;
    } catch (const ComputeError& e) {  // a run that cannot go on is a finished point with its cause
      sum["sim.failed"] = 1;
      std::ofstream(fs::path(dir) / "error.txt") << e.what() << "\n";
    }
  }
  return sum;
}

SweepTable gather_sweep(const SweepSpec& spec) {
  SweepTable t;
  for (const auto& p : spec.points) {
    t.sums.push_back(read_done(spec, p.index));
    for (const auto& [k, v] : t.sums.back()) t.columns.insert(k);
  }
  H5File out(spec.output, H5File::Mode::Create);
  out.group("/sweep");
  out.attr("/sweep", "file", spec.path);
  out.attr("/sweep", "scene", spec.scene_path);
  out.attr("/sweep", "keys", fmt::format("{}", fmt::join(spec.keys, " ")));
  out.attr("/sweep", "points", static_cast<long>(spec.points.size()));
  for (const auto& p : spec.points) {
    const std::string g = fmt::format("/points/point_{:05d}", p.index),
                      dir = point_dir(spec, p.index);
    out.group(g);
    out.attr(g, "overrides", p.label());
    if (fs::exists(fs::path(dir) / "solve.h5")) {
      H5File in((fs::path(dir) / "solve.h5").string(), H5File::Mode::Read);
      if (in.exists("/continuum")) out.copy_from(in, "/continuum", g + "/continuum");
    }
    if (fs::exists(fs::path(dir) / "run.h5")) {
      H5File in((fs::path(dir) / "run.h5").string(), H5File::Mode::Read);
      for (const char* grp : {run_paths::kObservables, run_paths::kSimulation})
        if (in.exists(grp)) out.copy_from(in, grp, g + grp);
    }
  }
  // The swept values (numeric ones) and every number the points reported.
  for (size_t k = 0; k < spec.keys.size(); ++k) {
    std::vector<double> col;
    bool numeric = true;
    for (const auto& p : spec.points) {
      const auto it = std::find_if(p.edits.begin(), p.edits.end(),
                                   [&](const SceneEdit& e) { return e.key == spec.keys[k]; });
      // A [[points]] entry may leave a key out: then the column is not numeric.
      if (it != p.edits.end() && std::holds_alternative<double>(it->value))
        col.push_back(std::get<double>(it->value));
      else if (it != p.edits.end() && std::holds_alternative<long>(it->value))
        col.push_back(static_cast<double>(std::get<long>(it->value)));
      else
        numeric = false;
    }
    if (numeric && col.size() == spec.points.size())
      out.write("/summary/" + spec.keys[k], col, "", "swept value");
  }
  for (const auto& c : t.columns) {
    std::vector<double> col;
    for (const auto& s : t.sums) col.push_back(s.count(c) ? s.at(c) : 0.0);
    out.write("/summary/" + c, col);
  }
  out.commit();
  return t;
}

}  // namespace granflux
