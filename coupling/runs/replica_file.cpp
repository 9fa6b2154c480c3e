// The replicated run file (see replica_file.hpp): parts in and out of bytes, the pooled
// measurement, the pooled summary (run_summary.hpp) and the file itself.
#include "coupling/runs/replica_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/error.hpp"
#include "core/file_header.hpp"
#include "coupling/runs/checkpoint.hpp"
#include "coupling/runs/observables_file.hpp"
#include "coupling/runs/replica_scatter.hpp"
#include "coupling/runs/replica_set.hpp"
#include "coupling/runs/run_paths.hpp"
#include "coupling/runs/run_setup.hpp"
#include "coupling/runs/run_summary.hpp"
#include "coupling/runs/simulation_file.hpp"
#include "particles/measurement.hpp"

namespace granflux {

std::string replica_paths::group(long k) { return fmt::format("{}/{}", kReplicas, k); }

std::vector<unsigned char> pack_parts(const std::vector<ReplicaPart>& parts) {
  size_t size = 8;
  for (const auto& p : parts) size += 16 + p.image.size();
  std::vector<unsigned char> out(size);
  size_t at = 0;
  auto put = [&](const void* data, size_t n) {
    if (n > 0) std::memcpy(out.data() + at, data, n);
    at += n;
  };
  const uint64_t count = parts.size();
  put(&count, 8);
  for (const auto& p : parts) {
    const uint64_t index = static_cast<uint64_t>(p.index), n = p.image.size();
    put(&index, 8), put(&n, 8), put(p.image.data(), n);
  }
  return out;
}

std::vector<ReplicaPart> unpack_parts(const std::vector<std::vector<unsigned char>>& packed) {
  std::vector<ReplicaPart> parts;
  for (const auto& buf : packed) {
    size_t at = 0;
    auto get = [&]() {
      if (at + 8 > buf.size()) throw ComputeError("a replica's part arrived incomplete");
      uint64_t v;
      std::memcpy(&v, buf.data() + at, 8);
      at += 8;
      return v;
    };
    for (uint64_t n = get(), i = 0; i < n; ++i) {
      ReplicaPart p;
      p.index = static_cast<long>(get());
      const uint64_t size = get();
      if (at + size > buf.size()) throw ComputeError("a replica's part arrived incomplete");
      p.image.assign(buf.begin() + static_cast<long>(at),
                     buf.begin() + static_cast<long>(at + size));
      at += size;
      parts.push_back(std::move(p));
    }
  }
  std::sort(parts.begin(), parts.end(),
            [](const ReplicaPart& a, const ReplicaPart& b) { return a.index < b.index; });
  return parts;
}

Measurement pooled_measurement(const std::vector<const Measurement*>& parts) {
  if (parts.empty()) throw ComputeError("pooling the measurements of no replica");
  std::vector<const BlockSeries*> blocks;
  for (const Measurement* m : parts) {
    if (m->histogram_vmax() != parts.front()->histogram_vmax())
      throw ComputeError("replicas measured histograms on different bins");
    blocks.push_back(&m->blocks());
  }
  return parts.front()->with_blocks(BlockSeries::pooled(blocks));
}

Measurement pooled_measurement(const Scene& scene, const std::vector<std::vector<double>>& states) {
  std::vector<Measurement> m;
  for (const auto& s : states) {
    m.emplace_back(measurement_config(scene));
    m.back().restore(s);
  }
  std::vector<const Measurement*> parts;
  for (const auto& x : m) parts.push_back(&x);
  return pooled_measurement(parts);
}

std::shared_ptr<Measurement> read_pooled_measurement(const H5File& f, const Scene& scene) {
  if (!f.exists(replica_paths::kPooled))
    throw InputError(fmt::format("{}: the replicated run pooled no replica (no {})", f.path(),
                                 replica_paths::kPooled));
  std::vector<std::vector<double>> states;
  for (double k : f.read(replica_paths::kPooled)) {
    const std::string d = replica_paths::group(static_cast<long>(k)) + run_paths::kMeasureState;
    if (!f.exists(d))
      throw InputError(fmt::format("{}: the pooled replica's blocks {} are missing", f.path(), d));
    states.push_back(read_finite(f, d, f.path()));
  }
  return std::make_shared<Measurement>(pooled_measurement(scene, states));
}

void write_replica_checkpoints(const std::string& path, const Scene& scene,
                               const std::vector<ReplicaPart>& parts) {
  write_checkpoint_file(path, scene, [&](H5File& f) {
    f.group(replica_paths::kReplicas);
    for (const auto& p : parts) {
      const H5File part(p.image, fmt::format("replica {}", p.index));
      const std::string g = replica_paths::group(p.index);
      for (const char* top : {run_paths::kCheckpoint, run_paths::kSimulation})
        if (part.exists(top)) f.copy_from(part, top, g + top);
      if (!part.exists(run_paths::kEngineState) &&
          part.has_attr(run_paths::kSimulation, "summary")) {
        const auto j =
            nlohmann::json::parse(part.read_attr_string(run_paths::kSimulation, "summary"));
        if (j.contains("error")) f.attr(g, "failure", j["error"].get<std::string>());
      }
    }
  });
}

namespace {

struct Replica {
  long index = 0;
  nlohmann::json summary;
  std::string failure, warnings;
  bool resumable = false;
  std::vector<double> state;  // the measurement's, when it measured
  std::vector<unsigned char> image;
};

// A replica's own values of the pooled run's globals and of n, T, q_x, from its /observables.
MeasuredProfiles own_values(const Replica& r, const MeasuredProfiles& pooled) {
  MeasuredProfiles out;
  const H5File part(r.image, fmt::format("replica {}", r.index));
  auto read = [&](const std::string& g, const std::string& name, std::vector<MeasuredValue>& to) {
    if (!part.exists(g + "/value")) return;
    MeasuredValue v;
    v.name = name;
    const std::vector<double> value = part.read(g + "/value"), error = part.read(g + "/error");
    for (size_t i = 0; i < value.size() && i < error.size(); ++i) {
      BlockEstimate e;
      e.value = value[i], e.error = error[i];
      v.v.push_back(e);
    }
    to.push_back(std::move(v));
  };
  const std::string o = run_paths::kObservables;
  for (const auto& g : pooled.globals) read(o + "/global/" + g.name, g.name, out.globals);
  for (const char* name : {"n", "T", "q_x"}) read(o + "/" + name, name, out.profiles);
  return out;
}

// The summary numbers of kRunSummary pooled over the replicas that ran.
void add_pooled_numbers(ResultRecord& s, const std::vector<const Replica*>& rs) {
  auto num = [](const Replica* r, const char* key) {
    const auto it = r->summary.find(key);
    return it != r->summary.end() && it->is_number() ? it->get<double>() : 0.0;
  };
  for (const SummaryItem& item : kRunSummary) {
    double sum = 0, weight = 0, out = 0;
    for (const Replica* r : rs) {
      const double v = num(r, item.name);
      const double w = item.pooling == Pooling::TimeWeighted  ? num(r, "time")
                       : item.pooling == Pooling::CpuWeighted ? num(r, "cpu_seconds")
                                                              : 1.0;
      sum += w * v, weight += w;
      if (item.pooling == Pooling::LargestMagnitude && std::abs(v) > std::abs(out)) out = v;
    }
    switch (item.pooling) {
      case Pooling::Sum:
        out = sum;
        break;
      case Pooling::First:
        out = rs.empty() ? 0.0 : num(rs.front(), item.name);
        break;
      case Pooling::LargestMagnitude:
        break;
      default:
        out = weight > 0 ? sum / weight : 0.0;
    }
    const bool whole = !rs.empty() && rs.front()->summary.contains(item.name) &&
                       rs.front()->summary[item.name].is_number_integer();
    s.add(item.name, whole ? ResultValue(static_cast<long>(std::llround(out))) : ResultValue(out),
          item.units, std::string(item.description) + (rs.size() > 1 ? " (replicas pooled)" : ""));
  }
}

WarmupInfo pooled_warmup(const std::vector<const Replica*>& rs) {
  WarmupInfo w;
  for (const Replica* r : rs) {
    const std::string method = r->summary.value("warmup", std::string());
    const WarmupMethod m = parse_choice<WarmupMethod>(method, "replica warm-up");
    if (w.method == WarmupMethod::None || m == WarmupMethod::Forced) w.method = m;
    w.duration = std::max(w.duration, r->summary.value("warmup_duration", 0.0));
  }
  return w;
}

}  // namespace

SimulationResult write_replicated_run(const std::string& path, const ReplicatedRun& run,
                                      const std::vector<ReplicaPart>& parts) {
  const Scene& scene = run.scene;
  std::vector<Replica> replicas;
  for (const auto& p : parts) {
    const H5File part(p.image, fmt::format("replica {}", p.index));
    Replica r;
    r.index = p.index;
    r.summary = nlohmann::json::parse(part.read_attr_string(run_paths::kSimulation, "summary"));
    r.failure = r.summary.value("error", std::string());
    if (part.has_attr(run_paths::kSimulation, "warnings"))
      r.warnings = part.read_attr_string(run_paths::kSimulation, "warnings");
    r.resumable = part.exists(run_paths::kEngineState);
    if (part.exists(run_paths::kMeasureState))
      r.state = read_finite(part, run_paths::kMeasureState, part.path());
    r.image = p.image;
    replicas.push_back(std::move(r));
  }
  SimulationResult out;
  std::vector<const Replica*> ran, pooled;
  std::vector<Measurement> measured;  // each pooled replica's, restored once
  for (const Replica& r : replicas) {
    if (!r.failure.empty()) {
      out.warnings.push_back(fmt::format("replica {} failed and is left out of the pooled run: {}",
                                         r.index, r.failure));
      continue;
    }
    ran.push_back(&r);
    if (!r.resumable) out.resumable = false;
    if (!r.warnings.empty())
      out.warnings.push_back(fmt::format("replica {}: {}", r.index, r.warnings));
    if (r.state.empty()) continue;
    Measurement m(measurement_config(scene));
    m.restore(r.state);
    if (m.blocks().blocks() == 0) continue;
    pooled.push_back(&r), measured.push_back(std::move(m));
  }
  out.stop = run.stop == StopReason::Running ? StopReason::Finished : run.stop;
  if (ran.empty()) {
    out.stop = StopReason::Failed;
    out.failure = fmt::format("every replica failed (replica {}: {})", replicas.front().index,
                              replicas.front().failure);
  }
  out.stopped = to_string(out.stop);
  if (!out.failure.empty())
    out.stopped += ": " + out.failure;
  else if (!out.resumable)
    out.stopped += " within a sample interval";
  ResultRecord& s = out.summary;
  s.add("stopped", out.stopped, "", "stopped");
  if (!out.failure.empty()) s.add("error", out.failure, "", "cause");
  s.add("replicas", scene.simulation.replicas, "", "replicas");
  s.add("replicas_pooled", static_cast<long>(pooled.size()), "", "  pooled in the measurement");
  s.add("replicas_failed", static_cast<long>(replicas.size() - ran.size()), "", "  failed");
  s.add("wall_seconds", run.wall_seconds, "s", "wall time");
  add_pooled_numbers(s, ran);
  s.add("seed", static_cast<long>(scene.simulation.seed), "", "seed");
  std::optional<Measurement> m;
  if (!measured.empty()) {
    std::vector<const Measurement*> parts;
    for (const Measurement& x : measured) parts.push_back(&x);
    m.emplace(pooled_measurement(parts));
    out.warmup = pooled_warmup(pooled);
    out.profiles = analyse_measurement(*m, {symmetric_driving(scene), true});
    std::vector<MeasuredProfiles> each;
    for (const Replica* r : pooled) each.push_back(own_values(*r, *out.profiles));
    out.profiles->checks.push_back(replica_scatter(each));
  } else if (scene.measure.enabled) {
    out.warnings.push_back("no replica completed a measurement block; no /observables written");
  }
  const MeasureSpec& spec = scene.measure;
  if (spec.enabled && spec.target != MeasureTarget::None)
    add_target_items(s, spec, m ? target_estimate(*m, to_string(spec.target)) : BlockEstimate{},
                     out.stop == StopReason::TargetReached);
  if (out.profiles)
    add_measurement_items(s, *out.profiles, out.warmup, "warm-up duration (longest replica)");

  H5File f(path, H5File::Mode::Create);
  write_scene_and_program(f, scene);
  write_simulation(f, s);
  if (out.profiles) write_observables(f, *out.profiles, spec, out.warmup);
  f.group(replica_paths::kReplicas);
  f.attr(replica_paths::kReplicas, "count", scene.simulation.replicas);
  std::vector<double> pooled_index;
  for (const Replica* r : pooled) pooled_index.push_back(static_cast<double>(r->index));
  if (!pooled_index.empty()) f.write(replica_paths::kPooled, pooled_index, "1");
  for (size_t i = 0; i < parts.size(); ++i) {
    const H5File part(parts[i].image, fmt::format("replica {}", parts[i].index));
    const std::string g = replica_paths::group(parts[i].index);
    for (const char* top :
         {run_paths::kSimulation, run_paths::kObservables, run_paths::kCheckpoint})
      if (part.exists(top)) f.copy_from(part, top, g + top);
    f.attr(g, "seed", static_cast<long>(replica_seed(scene.simulation.seed, parts[i].index)));
    if (!replicas[i].failure.empty()) f.attr(g, "failure", replicas[i].failure);
  }
  f.commit();
  return out;
}

}  // namespace granflux
