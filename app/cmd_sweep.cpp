// `granflux sweep SWEEP.toml`: every point of a grid or list of scenes, simulated and/or solved, on a
// thread pool (or MPI ranks when built with GRANFLUX_MPI and started by mpirun), resumable, gathered
// into one HDF5 file with a group per point and a summary table.
#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "app/commands.hpp"
#include "app/sweep_ranks.hpp"
#include "continuum/result_file.hpp"
#include "core/error.hpp"
#include "core/h5file.hpp"
#include "coupling/sweep.hpp"

namespace granflux::app {

namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string sweep;
  int threads = -1;
  bool json = false;
};

struct Interrupted : std::exception {
  const char* what() const noexcept override { return "interrupted"; }
};

// Numbers of a JSON summary, flattened with a prefix (nested objects joined by '.').
void flatten(const nlohmann::json& j, const std::string& prefix, PointSummary& out) {
  for (const auto& [k, v] : j.items()) {
    if (v.is_number()) out[prefix + k] = v.get<double>();
    else if (v.is_boolean()) out[prefix + k] = v.get<bool>() ? 1.0 : 0.0;
    else if (v.is_object()) flatten(v, prefix + k + ".", out);
  }
}

PointSummary run_one(const SweepSpec& spec, const SweepPoint& p, const std::string& dir) {
  const Scene scene = load_scene(spec.scene_path, p.sets());
  PointSummary sum;
  if (spec.solve) {
    nlohmann::json j;
    solve_scene(scene, (fs::path(dir) / "solve.h5").string(), &j);
    flatten(j, "theory.", sum);
  }
  if (spec.simulate) {
    SimulateArgs a;
    a.quiet = true;
    nlohmann::json j;
    try {
      const int rc = simulate_scene(scene, (fs::path(dir) / "run.h5").string(), a, &j);
      if (rc == 130) throw Interrupted();
      flatten(j, "sim.", sum);
      sum["sim.failed"] = 0;
    } catch (const ComputeError& e) {  // a run that cannot go on is a finished point with its cause
      sum["sim.failed"] = 1;
      std::ofstream(fs::path(dir) / "error.txt") << e.what() << "\n";
    }
  }
  return sum;
}

void gather(const SweepSpec& spec, bool json) {
  std::set<std::string> columns;
  std::vector<PointSummary> sums;
  for (const auto& p : spec.points) {
    sums.push_back(read_done(spec, p.index));
    for (const auto& [k, v] : sums.back()) columns.insert(k);
  }
  H5File out(spec.output, H5File::Mode::Create);
  out.group("/sweep");
  out.attr("/sweep", "file", spec.path);
  out.attr("/sweep", "scene", spec.scene_path);
  out.attr("/sweep", "keys", fmt::format("{}", fmt::join(spec.keys, " ")));
  out.attr("/sweep", "points", static_cast<long>(spec.points.size()));
  for (const auto& p : spec.points) {
    const std::string g = fmt::format("/points/point_{:05d}", p.index), dir = point_dir(spec, p.index);
    out.group(g);
    out.attr(g, "overrides", p.label());
    if (fs::exists(fs::path(dir) / "solve.h5")) {
      H5File in((fs::path(dir) / "solve.h5").string(), H5File::Mode::Read);
      if (in.exists("/continuum")) out.copy_from(in, "/continuum", g + "/continuum");
    }
    if (fs::exists(fs::path(dir) / "run.h5")) {
      H5File in((fs::path(dir) / "run.h5").string(), H5File::Mode::Read);
      for (const char* grp : {"/observables", "/simulation"})
        if (in.exists(grp)) out.copy_from(in, grp, g + grp);
    }
  }
  // Summary table: the swept values (numeric ones) and every number the points reported.
  for (size_t k = 0; k < spec.keys.size(); ++k) {
    std::vector<double> col;
    bool numeric = true;
    for (const auto& p : spec.points) {
      try {
        size_t used = 0;
        col.push_back(std::stod(p.overrides[k].second, &used));
        numeric = numeric && used == p.overrides[k].second.size();
      } catch (const std::exception&) {
        numeric = false;
      }
    }
    if (numeric && col.size() == spec.points.size()) out.write("/summary/" + spec.keys[k], col, "", "swept value");
  }
  for (const auto& c : columns) {
    std::vector<double> col;
    for (const auto& s : sums) col.push_back(s.count(c) ? s.at(c) : 0.0);
    out.write("/summary/" + c, col);
  }
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (size_t i = 0; i < spec.points.size(); ++i) j.push_back({{"overrides", spec.points[i].label()}, {"summary", sums[i]}});
    fmt::print("{}\n", j.dump(2));
    return;
  }
  const std::vector<std::string> show = {"theory.pressure", "theory.T0_mean", "sim.mean_kinetic_energy_per_particle",
                                         "sim.pressure", "sim.collisions", "sim.cpu_seconds"};
  fmt::print("{:<40}", "point");
  for (const auto& c : show)
    if (columns.count(c)) fmt::print(" {:>16}", c.substr(c.find('.') + 1).substr(0, 16));
  fmt::print("\n");
  for (size_t i = 0; i < spec.points.size(); ++i) {
    fmt::print("{:<40}", spec.points[i].label().substr(0, 40));
    for (const auto& c : show)
      if (columns.count(c)) fmt::print(" {:>16.6g}", sums[i].count(c) ? sums[i].at(c) : 0.0);
    fmt::print("\n");
  }
}

int run_sweep(const SweepArgs& a) {
  SweepSpec spec = load_sweep(a.sweep);
  if (a.threads >= 0) spec.threads = a.threads;
  for (const auto& p : spec.points) {  // every point must be a valid scene before anything runs
    try {
      load_scene(spec.scene_path, p.sets());
    } catch (const InputError& e) {
      throw InputError(fmt::format("sweep point {} ({}): {}", p.index, p.label(), e.what()));
    }
  }
  install_interrupt_handlers();
  SweepRanks ranks;
  auto runner = [&](const SweepPoint& p, const std::string& dir) {
    const PointSummary s = run_one(spec, p, dir);
    if (interrupt_signal()) throw Interrupted();
    return s;
  };
  int ran = 0;
  try {
    ran = ranks.active() ? ranks.run(spec, runner)
                         : run_on_pool(spec, runner, spec.threads, &interrupt_signal(), [](int d, int t) {
                             fmt::print(stderr, "granflux sweep: {}/{} points\n", d, t);
                           });
  } catch (const ComputeError& e) {
    if (!interrupt_signal()) throw;
  }
  if (interrupt_signal()) {
    fmt::print(stderr, "granflux sweep: interrupted; finished points are kept in {} (run again to continue)\n",
               spec.workdir);
    return 130;
  }
  int missing = 0;
  for (const auto& p : spec.points) missing += !point_done(spec, p.index);
  if (!ranks.is_root()) return 0;
  if (missing) throw ComputeError(fmt::format("sweep: {} points are not finished", missing));
  gather(spec, a.json);
  fmt::print(stderr, "granflux sweep: {} points ({} run now, {} from earlier), wrote {}\n", spec.points.size(), ran,
             spec.points.size() - ran, spec.output);
  return 0;
}

}  // namespace

std::function<int()> add_sweep(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand("sweep", "Run a grid or list of scenes (simulation and/or theory), resumable");
  cmd->add_option("SWEEP", args->sweep, "Sweep file (TOML: [sweep] scene, run; [grid] or [[points]])")->required();
  cmd->add_option("--threads", args->threads, "Worker threads (default: sweep.threads, 0 = all cores)");
  cmd->add_flag("--json", args->json, "Print the gathered summary as JSON on stdout");
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    return run_sweep(*args);
  };
}

}  // namespace granflux::app
