// In-process A/B of replicas on the Fig. 2 scene (given warm-up; periodic checkpoints every C
// sample intervals, none when C = 0), rounds
// alternating, wall seconds of each variant per round:
//   alone  one run of 2B collisions on one thread (R = 1 with the same total);
//   pair   two single runs of B collisions (the replicas' seeds) on two std::threads, each writing
//          its own file: separate replica runs, the least replicas can cost;
//   pooled ReplicaSet R = 2 on 2 threads, B each, pooled and written;
//   seq    the two single runs one after the other; pooled1: ReplicaSet R = 2 on one thread.
// Printed: medians and the median over rounds of pooled/pair, pooled1/seq (the merge) and
// alone/pooled (the speed-up at a fixed total). Then the wall time to a fixed pooled error: q_outer
// to the relative error E (measure.target, automatic warm-up), R = 1 against R = 2 on 2 threads,
// alternating, seed k in round k: the ratio of the summed wall times and of the summed collisions.
//   ./build/release/bench/bench_replicas_ab [ROUNDS] [B] [C] [E]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "core/scene.hpp"
#include "core/scene_edit.hpp"
#include "coupling/runs/replica_set.hpp"
#include "coupling/runs/simulation_run.hpp"

using namespace granflux;

namespace {
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
bool checkpoints = false;
void single(const Scene& s, const std::string& path) {
  SimulationRun run(s);
  if (checkpoints) run.set_checkpoint_path(path + ".checkpoint");
  run.run();
  run.write(path, run.result());
}
}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const long B = argc > 2 ? std::atol(argv[2]) : 3000000;
  const long C = argc > 3 ? std::atol(argv[3]) : 0;
  const double E = argc > 4 ? std::atof(argv[4]) : 0.001;
  checkpoints = C > 0;
  const std::string dir = std::filesystem::temp_directory_path().string();
  const Scene base = load_scene_with("examples/fig2.toml",
                                     {{"measure.warmup", 2000.0, ""},
                                      {"simulation.checkpoint_every", C > 0 ? C : 1000000000L, ""},
                                      {"simulation.collisions", B, ""}});
  const Scene two = edited(base, {{"simulation.replicas", 2L, ""}});
  const Scene r0 = replica_scene(two, 0), r1 = replica_scene(two, 1);
  const Scene twice = edited(base, {{"simulation.collisions", 2 * B, ""}});
  std::vector<double> alone, pair, pooled, seq, pooled1;
  auto replicas = [&](int threads) {
    const std::string out = dir + "/granflux_ab_pooled.h5";
    ReplicaSet set(two, {threads, false, nullptr, checkpoints ? out + ".checkpoint" : ""});
    set.run(nullptr, {});
    set.write(out);
  };
  for (int k = 0; k < rounds; ++k) {
    double t = now();
    single(twice, dir + "/granflux_ab_alone.h5");
    alone.push_back(now() - t);
    t = now();
    std::thread a([&] { single(r0, dir + "/granflux_ab_0.h5"); });
    single(r1, dir + "/granflux_ab_1.h5");
    a.join();
    pair.push_back(now() - t);
    t = now();
    replicas(2);
    pooled.push_back(now() - t);
    t = now();
    single(r0, dir + "/granflux_ab_0.h5");
    single(r1, dir + "/granflux_ab_1.h5");
    seq.push_back(now() - t);
    t = now();
    replicas(1);
    pooled1.push_back(now() - t);
    fmt::print("round {}: alone {:.2f} s, pair {:.2f}, pooled {:.2f}, seq {:.2f}, pooled1 {:.2f}\n",
               k + 1, alone.back(), pair.back(), pooled.back(), seq.back(), pooled1.back());
  }
  std::vector<double> merge2, merge1, speedup, ideal;
  for (int k = 0; k < rounds; ++k) {
    merge2.push_back(pooled[k] / pair[k]), merge1.push_back(pooled1[k] / seq[k]);
    speedup.push_back(alone[k] / pooled[k]), ideal.push_back(alone[k] / pair[k]);
  }
  fmt::print("medians over {} rounds, B = {} collisions per replica, checkpoints every {}:\n",
             rounds, B, C > 0 ? std::to_string(C) : std::string("(none)"));
  fmt::print("  pooled / pair (merge, 2 threads)  {:.3f}\n", median(merge2));
  fmt::print("  pooled1 / seq (merge, 1 thread)   {:.3f}\n", median(merge1));
  fmt::print("  alone / pooled (speed-up)         {:.3f}\n", median(speedup));
  fmt::print("  alone / pair (the machine's own)  {:.3f}\n", median(ideal));

  const Scene target = load_scene_with(
      "examples/fig2.toml", {{"measure.target", std::string("q_outer"), ""},
                             {"measure.target_rel_error", E, ""},
                             {"simulation.checkpoint_every", C > 0 ? C : 1000000000L, ""},
                             {"simulation.collisions", 2000000000L, ""}});
  std::vector<double> t1, t2, ratio;
  long c1 = 0, c2 = 0, sum1 = 0, sum2 = 0;
  for (int k = 0; k < rounds; ++k) {
    const Scene seeded = edited(target, {{"simulation.seed", static_cast<long>(k + 1), ""}});
    double t = now();
    {
      SimulationRun run(seeded);
      if (checkpoints) run.set_checkpoint_path(dir + "/granflux_ab_t1.h5.checkpoint");
      run.run();
      const SimulationResult r = run.result();
      run.write(dir + "/granflux_ab_t1.h5", r);
      c1 = static_cast<long>(r.summary.number("collisions"));
    }
    t1.push_back(now() - t);
    t = now();
    {
      const std::string out = dir + "/granflux_ab_t2.h5";
      ReplicaSet set(edited(seeded, {{"simulation.replicas", 2L, ""}}),
                     {2, false, nullptr, checkpoints ? out + ".checkpoint" : ""});
      set.run(nullptr, {});
      c2 = static_cast<long>(set.write(out).summary.number("collisions"));
    }
    t2.push_back(now() - t);
    ratio.push_back(t1.back() / t2.back());
    sum1 += c1, sum2 += c2;
    fmt::print("target round {}: R = 1 {:.2f} s ({} collisions), R = 2 {:.2f} s ({})\n", k + 1,
               t1.back(), c1, t2.back(), c2);
  }
  double w1 = 0, w2 = 0;
  for (int k = 0; k < rounds; ++k) w1 += t1[k], w2 += t2[k];
  fmt::print(
      "q_outer to +-{:g} %: wall R = 1 / R = 2 on 2 threads: {:.3f} over all rounds (median "
      "of rounds {:.3f}); collisions R = 2 / R = 1: {:.3f}\n",
      100 * E, w1 / w2, median(ratio), static_cast<double>(sum2) / static_cast<double>(sum1));
}
