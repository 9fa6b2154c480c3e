// The shared workflows (see workflows.hpp).
#include "coupling/workflows.hpp"

#include <fmt/format.h>

#include <memory>

#include "core/error.hpp"
#include "core/output_file.hpp"

namespace granflux {

SimulationResult simulate_to_file(const Scene& scene, const SimulateToFile& request,
                                  const std::function<void(SimulationRun&)>& drive) {
  const OutputGuard guard(request.output, request.inputs);
  std::unique_ptr<OutputGuard> snapshot_guard;
  if (!scene.simulation.snapshot_file.empty()) {
    std::vector<std::string> others = request.inputs;
    others.push_back(request.output);
    snapshot_guard = std::make_unique<OutputGuard>(scene.simulation.snapshot_file, others,
                                                   "simulation.snapshot_file");
  }
  SimulationRun run(scene, request.check);
  if (!request.resume.empty()) run.resume(request.resume);
  run.set_checkpoint_path(request.output + ".checkpoint");
  if (drive)
    drive(run);
  else
    run.run();
  const SimulationResult r = run.result();
  run.write(request.output, r);
  return r;
}

SteadySolution solve_to_file(const Scene& scene, const std::string& output,
                             const std::vector<std::string>& inputs) {
  const OutputGuard guard(output, inputs);
  SteadySolution s = SteadySolution::solve(scene);
  s.save(output);
  return s;
}

RunFit fit_to_file(const RunData& run, const std::string& output, int groups,
                   const std::string& closure) {
  const OutputGuard guard(output, {run.path});
  RunFit r = fit_run(run, groups, closure);
  r.save(output);
  return r;
}

ResultRecord ClosureComparison::record() const {
  ResultRecord rec = comparison.record();
  if (eos) eos->add_to(rec);
  if (local) local->add_to(rec);
  return rec;
}

std::vector<ClosureComparison> compare_closures(const RunData& run, const Observed& obs,
                                                const std::vector<std::string>& closures,
                                                const std::vector<SceneEdit>& edits,
                                                const CompareOptions& options) {
  if (obs.T.empty() || obs.n.empty())
    throw InputError(
        fmt::format("{}: compare needs the measured T and n (observers n, T)", run.path));
  std::vector<std::string> names = closures;
  if (names.empty()) names.push_back(run.scene.closure.name);
  std::vector<ClosureComparison> out;
  for (const auto& name : names) {
    std::vector<SceneEdit> e = {{"closure.name", name, ""}};
    e.insert(e.end(), edits.begin(), edits.end());
    ClosureComparison c;
    c.scene = theory_scene(run, e);
    c.comparison = compare_run(c.scene, obs, options.wall_layer);
    if (!obs.p.empty()) c.eos = local_eos_test(c.scene, obs, options.wall_layer);
    if (options.local) c.local = local_flux_test(c.scene, obs);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace granflux
