// Sweep files, bookkeeping and the thread pool (see sweep.hpp).
#include "coupling/sweeps/sweep.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "core/fingerprint.hpp"
#include "core/scene.hpp"
#include "core/toml_table.hpp"

namespace granflux {

namespace fs = std::filesystem;

std::string SweepPoint::label() const {
  std::string s;
  for (const SceneEdit& e : edits)
    s += (s.empty() ? "" : " ") + e.key + "=" + toml_literal(e.value);
  return s;
}

namespace {
SceneEdit edit_of(const std::string& key, const toml::node& n) {
  if (auto s = n.value_exact<std::string>()) return {key, *s, ""};
  if (auto d = n.value_exact<double>()) return {key, *d, ""};
  if (auto i = n.value_exact<int64_t>()) return {key, static_cast<long>(*i), ""};
  if (auto b = n.value_exact<bool>()) return {key, *b, ""};
  throw InputError(fmt::format("sweep: values of '{}' must be numbers, booleans or strings", key));
}
}  // namespace

SweepSpec load_sweep(const std::string& path) {
  SweepSpec s;
  s.path = path;
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("sweep {}: TOML error at line {}: {}", path, e.source().begin.line,
                                 e.description()));
  }
  TableReader top(&root, "", "sweep");
  const toml::table* sw = top.table("sweep");
  const toml::node* grid_node = top.raw("grid");
  const toml::node* points_node = top.raw("points");
  top.reject_unknown();
  if (!sw)
    throw InputError(fmt::format("sweep {}: a [sweep] table is required (scene, run)", path));
  TableReader r(sw, "sweep", "sweep");
  if (!r.has("scene"))
    throw InputError("sweep: key 'sweep.scene' is required (the base scene file)");
  const fs::path dir = fs::path(path).parent_path();
  s.scene_path = (dir / r.string("scene", "")).string();
  for (const auto& v : r.strings("run")) {
    if (v == "simulate")
      s.simulate = true;
    else if (v == "solve")
      s.solve = true;
    else
      throw InputError(fmt::format(
          "sweep: key 'sweep.run' entry \"{}\" is not allowed (allowed: simulate, solve)", v));
  }
  if (!s.simulate && !s.solve)
    throw InputError("sweep: key 'sweep.run' must list \"simulate\" and/or \"solve\"");
  const long threads = r.integer("threads", 0);
  if (threads < 0 || threads > 1024)
    throw InputError(fmt::format(
        "sweep: key 'sweep.threads' = {} is out of range (allowed: 0 to 1024)", threads));
  s.threads = static_cast<int>(threads);
  const std::string stem = fs::path(path).stem().string();
  // Relative paths are relative to the sweep file, like the scene.
  s.output = (dir / r.string("output", stem + ".h5")).string();
  s.workdir = r.has("workdir") ? (dir / r.string("workdir", "")).string()
                               : fs::path(s.output).replace_extension(".d").string();
  r.reject_unknown();

  const toml::table* grid = grid_node ? grid_node->as_table() : nullptr;
  const toml::array* points = points_node ? points_node->as_array() : nullptr;
  if (grid_node && !grid) throw InputError("sweep: [grid] must be a table of KEY = [values]");
  if (points_node && !points) throw InputError("sweep: [[points]] must be an array of tables");
  if (grid && points) throw InputError("sweep: give either [grid] or [[points]], not both");
  if (grid) {
    std::vector<std::vector<SceneEdit>> values;
    for (const auto& [k, v] : *grid) {
      const toml::array* a = v.as_array();
      if (!a || a->empty())
        throw InputError(fmt::format("sweep: 'grid.\"{}\"' must be a non-empty list", k.str()));
      s.keys.emplace_back(k.str());
      values.emplace_back();
      for (const auto& x : *a) values.back().push_back(edit_of(std::string(k.str()), x));
    }
    size_t total = 1;
    for (const auto& v : values) total *= v.size();
    if (total > 1000000)
      throw InputError(fmt::format("sweep: the grid has {} points (at most 1e6)", total));
    for (size_t p = 0; p < total; ++p) {
      SweepPoint pt;
      pt.index = static_cast<int>(p);
      size_t rest = p;
      for (size_t k = s.keys.size(); k-- > 0;) {  // last key varies fastest
        pt.edits.insert(pt.edits.begin(), values[k][rest % values[k].size()]);
        rest /= values[k].size();
      }
      s.points.push_back(pt);
    }
  } else if (points) {
    for (const auto& e : *points) {
      const toml::table* t = e.as_table();
      if (!t) throw InputError("sweep: each [[points]] entry must be a table of KEY = VALUE");
      SweepPoint pt;
      pt.index = static_cast<int>(s.points.size());
      for (const auto& [k, v] : *t) {
        pt.edits.push_back(edit_of(std::string(k.str()), v));
        if (std::find(s.keys.begin(), s.keys.end(), std::string(k.str())) == s.keys.end())
          s.keys.emplace_back(k.str());
      }
      s.points.push_back(pt);
    }
  }
  if (s.points.empty()) throw InputError("sweep: no points (give a [grid] or [[points]])");
  return s;
}

void check_points(SweepSpec& spec) {
  for (auto& p : spec.points) {
    std::string echo;
    try {
      echo = load_scene_with(spec.scene_path, p.edits).echo();
    } catch (const InputError& e) {
      throw InputError(fmt::format("sweep point {} ({}): {}", p.index, p.label(), e.what()));
    }
    echo += fmt::format("\n# run: simulate {} solve {}\n", spec.simulate, spec.solve);
    p.fingerprint = fingerprint(echo);
  }
}

std::string point_dir(const SweepSpec& s, int index) {
  return (fs::path(s.workdir) / fmt::format("point_{:05d}", index)).string();
}

bool point_done(const SweepSpec& s, int index) {
  std::ifstream in(fs::path(point_dir(s, index)) / "done");
  if (!in) return false;
  const std::string& want = s.points.at(static_cast<size_t>(index)).fingerprint;
  if (want.empty()) return true;
  for (std::string line; std::getline(in, line);)
    if (line == "# fingerprint " + want) return true;
  return false;  // finished for another scene: stale
}

void run_point(const SweepSpec& s, const SweepPoint& p, const PointRunner& run) {
  const std::string dir = point_dir(s, p.index);
  fs::create_directories(dir);
  const PointSummary sum = run(p, dir);
  const std::string tmp = (fs::path(dir) / "done.tmp").string();
  {
    std::ofstream out(tmp);
    out << "# " << p.label() << "\n";
    if (!p.fingerprint.empty()) out << "# fingerprint " << p.fingerprint << "\n";
    out.precision(17);
    for (const auto& [k, v] : sum)
      if (std::isfinite(v))
        out << k << " " << v << "\n";  // a number a point did not report stays absent
  }
  fs::rename(tmp, fs::path(dir) / "done");
}

PointSummary read_done(const SweepSpec& s, int index) {
  const fs::path file = fs::path(point_dir(s, index)) / "done";
  std::ifstream in(file);
  PointSummary sum;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string k, rest;
    double v = 0;
    // Every line is "key value" with a finite value: a damaged summary would drop or poison a
    // column.
    if (!(ls >> k >> v) || !std::isfinite(v) || (ls >> rest))
      throw InputError(
          fmt::format("{}: line {} is not \"key finite-number\" ({:.60}); the point's summary is "
                      "damaged (delete the file to run the point again)",
                      file.string(), number, line));
    sum[k] = v;
  }
  return sum;
}

int run_on_pool(const SweepSpec& s, const PointRunner& run, int threads,
                const std::atomic<int>* stop, const std::function<void(int, int)>& progress) {
  std::vector<int> todo;
  for (const auto& p : s.points)
    if (!point_done(s, p.index)) todo.push_back(p.index);
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::mutex err_mutex;
  std::string first_error;
  auto worker = [&] {
    for (;;) {
      if (stop && *stop) return;
      const size_t k = next++;
      if (k >= todo.size()) return;
      try {
        run_point(s, s.points[todo[k]], run);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> g(err_mutex);
        if (first_error.empty())
          first_error =
              fmt::format("point {} ({}): {}", todo[k], s.points[todo[k]].label(), e.what());
        return;
      }
      const int d = ++done;
      if (progress) {
        std::lock_guard<std::mutex> g(err_mutex);
        progress(d, static_cast<int>(todo.size()));
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::min<int>(threads, static_cast<int>(todo.size())); ++t)
    pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (!first_error.empty()) throw ComputeError("sweep: " + first_error);
  return done;
}

}  // namespace granflux
