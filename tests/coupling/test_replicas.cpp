// Replicas pooled into one run: the pooled file equals a pooling made by hand from separate runs of
// the replicas' scenes, the bits do not depend on the thread count, the pooled error bars agree
// with the scatter of independent replicas, and the scatter check holds on synthetic replicas.
#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/block_average.hpp"
#include "core/h5file.hpp"
#include "core/scene_edit.hpp"
#include "coupling/runs/replica_file.hpp"
#include "coupling/runs/replica_scatter.hpp"
#include "coupling/runs/replica_set.hpp"
#include "coupling/runs/run_data.hpp"
#include "coupling/runs/run_paths.hpp"
#include "coupling/runs/run_setup.hpp"
#include "coupling/workflows.hpp"
#include "particles/measurement.hpp"

using namespace granflux;

namespace {
const char* kBox = R"([system]
N = 64
Lx = 12.0
Ly = 10.0
alpha = 0.9
[walls.left]
kind = "sawtooth"
v_drive = 0.3
[walls.right]
kind = "sawtooth"
v_drive = 0.3
[simulation]
collisions = 30000
seed = 11
[measure]
observers = ["n", "T", "q_kin", "q_int", "p_xx"]
stripe_width = 1.0
warmup = 100.0
)";

Scene box(long replicas, long seed = 11) {
  return edited(parse_scene(kBox, "box"),
                {{"simulation.replicas", replicas, ""}, {"simulation.seed", seed, ""}});
}

std::string temp(const std::string& name) { return ::testing::TempDir() + "granflux_" + name; }

nlohmann::json summary(const std::string& path) {
  const H5File f(path, H5File::Mode::Read);
  return nlohmann::json::parse(f.read_attr_string(run_paths::kSimulation, "summary"));
}

// The blocks of a measurement state (BlockSeries::state's layout) after those of another, by hand.
std::vector<double> concatenated(const Measurement& a, const Measurement& b) {
  const std::vector<double> sa = a.blocks().state(), sb = b.blocks().state();
  const size_t w = static_cast<size_t>(sa[0]), na = static_cast<size_t>(sa[3]),
               nb = static_cast<size_t>(sb[3]);
  EXPECT_EQ(sa[2], 1.0);  // one sample interval per block in both
  EXPECT_EQ(sb[2], 1.0);
  std::vector<double> s = {sa[0], sa[1], 1.0,          static_cast<double>(na + nb),
                           0.0,   0.0,   sa[6] + sb[6]};
  for (size_t c = 0; c < w; ++c) s.push_back(0.0);                            // pending
  for (size_t c = 0; c < w; ++c) s.push_back(sa[7 + w + c] + sb[7 + w + c]);  // totals
  s.insert(s.end(), sa.begin() + 7 + 2 * w, sa.begin() + 7 + 2 * w + na);     // durations
  s.insert(s.end(), sb.begin() + 7 + 2 * w, sb.begin() + 7 + 2 * w + nb);
  s.insert(s.end(), sa.begin() + 7 + 2 * w + na, sa.end());  // blocks
  s.insert(s.end(), sb.begin() + 7 + 2 * w + nb, sb.end());
  return s;
}
}  // namespace

TEST(Replicas, SeedsAreTheScenesForReplicaZeroAndDistinctElse) {
  EXPECT_EQ(replica_seed(11, 0), 11u);
  EXPECT_NE(replica_seed(11, 1), replica_seed(12, 1));
  EXPECT_NE(replica_seed(11, 1), replica_seed(11, 2));
  EXPECT_LT(replica_seed(~0ul >> 1, 3), 1ul << 63);
  const Scene r = replica_scene(box(4), 2);
  EXPECT_EQ(r.simulation.seed, replica_seed(11, 2));
  EXPECT_EQ(r.simulation.replicas, 1);
}

TEST(Replicas, PoolingEqualsAHandMadePoolingOfSeparateRuns) {
  const Scene s = box(2);
  const std::string pooled_path = temp("replicas_pooled.h5");
  simulate_to_file(s, {pooled_path, {}, "", false, 2});
  const RunData pooled = load_run(pooled_path);

  std::vector<RunData> single;
  double time = 0, power = 0;
  long collisions = 0;
  for (long k = 0; k < 2; ++k) {
    const std::string p = temp("replica_" + std::to_string(k) + ".h5");
    simulate_to_file(replica_scene(s, k), {p, {}, "", false});
    single.push_back(load_run(p));
    const nlohmann::json j = summary(p);
    collisions += j["collisions"].get<long>();
    time += j["time"].get<double>();
    power += j["time"].get<double>() * j["wall_power_left"].get<double>();
  }
  Measurement by_hand = *single[0].measurement;
  BlockSeries series(by_hand.blocks().width());
  series.restore(concatenated(*single[0].measurement, *single[1].measurement));
  by_hand.replace_blocks(series);
  const MeasuredProfiles p = analyse_measurement(by_hand, {symmetric_driving(s), false, true});
  const MeasuredProfiles& q = pooled.profiles;
  EXPECT_EQ(q.blocks, p.blocks);
  EXPECT_EQ(q.duration, p.duration);
  for (auto set : {&MeasuredProfiles::profiles, &MeasuredProfiles::globals}) {
    ASSERT_EQ((q.*set).size(), (p.*set).size());
    for (size_t i = 0; i < (p.*set).size(); ++i)
      for (size_t k = 0; k < (p.*set)[i].v.size(); ++k) {
        EXPECT_EQ((q.*set)[i].v[k].value, (p.*set)[i].v[k].value) << (p.*set)[i].name << k;
        EXPECT_EQ((q.*set)[i].v[k].error, (p.*set)[i].v[k].error) << (p.*set)[i].name << k;
      }
  }
  const nlohmann::json j = summary(pooled_path);
  EXPECT_EQ(j["collisions"].get<long>(), collisions);
  EXPECT_DOUBLE_EQ(j["time"].get<double>(), time);
  EXPECT_NEAR(j["wall_power_left"].get<double>(), power / time, 1e-15 * std::abs(power / time));
  EXPECT_EQ(j["replicas_pooled"].get<long>(), 2);
}

TEST(Replicas, SameBitsOnOneThreadAndOnThree) {
  const Scene s = box(3);
  simulate_to_file(s, {temp("replicas_t1.h5"), {}, "", false, 1});
  simulate_to_file(s, {temp("replicas_t3.h5"), {}, "", false, 3});
  const RunData a = load_run(temp("replicas_t1.h5")), b = load_run(temp("replicas_t3.h5"));
  for (size_t i = 0; i < a.profiles.profiles.size(); ++i)
    for (size_t k = 0; k < a.profiles.profiles[i].v.size(); ++k) {
      EXPECT_EQ(a.profiles.profiles[i].v[k].value, b.profiles.profiles[i].v[k].value);
      EXPECT_EQ(a.profiles.profiles[i].v[k].error, b.profiles.profiles[i].v[k].error);
    }
  nlohmann::json ja = summary(temp("replicas_t1.h5")), jb = summary(temp("replicas_t3.h5"));
  for (const char* timing : {"cpu_seconds", "collisions_per_second", "wall_seconds"})
    ja.erase(timing), jb.erase(timing);
  EXPECT_EQ(ja.dump(), jb.dump());
}

// Three runs of 8 replicas: for each global x, sum over runs of sum_k (x_k - mean)^2 / (8 s_p^2),
// with s_p the pooled error, is chi2 with 21 dof when the pooled error is right. The two-sided 1 %
// bounds [8.03, 41.4] / 21 see a pooled error wrong by a factor 1.40 (too small) or 0.62 (too
// large).
TEST(Replicas, PooledErrorsAgreeWithTheScatterOfEightIndependentReplicas) {
  for (const char* name : {"T0", "pressure"}) {
    double chi2 = 0;
    int dof = 0;
    for (long seed : {101, 202, 303}) {
      const Scene s = box(8, seed);
      const std::string path = temp("replicas_scatter.h5");
      simulate_to_file(s, {path, {}, "", false, 2});
      const RunData pooled = load_run(path);
      const double sp = pooled.profiles.global(name)->v[0].error;
      const H5File f(path, H5File::Mode::Read);
      std::vector<double> x;
      for (long k = 0; k < 8; ++k) {
        Measurement m(measurement_config(s));
        m.restore(f.read(replica_paths::group(k) + run_paths::kMeasureState));
        x.push_back(analyse_measurement(m, {true, false, false}).global(name)->v[0].value);
      }
      double mean = 0;
      for (double v : x) mean += v / 8;
      for (double v : x) chi2 += (v - mean) * (v - mean) / (8 * sp * sp);
      dof += 7;
    }
    EXPECT_GT(chi2, gsl_cdf_chisq_Pinv(0.005, dof)) << name << ": pooled errors too large";
    EXPECT_LT(chi2, gsl_cdf_chisq_Pinv(0.995, dof)) << name << ": pooled errors too small";
    std::printf("%s: chi2 = %.2f for %d dof (bounds %.2f, %.2f)\n", name, chi2, dof,
                gsl_cdf_chisq_Pinv(0.005, dof), gsl_cdf_chisq_Pinv(0.995, dof));
  }
}

TEST(Replicas, RefusesHistogramsOnAutomaticBinsAndSnapshots) {
  const Scene h =
      edited(box(2), {{"measure.observers", std::vector<std::string>{"n", "T", "histograms"}, ""}});
  EXPECT_THROW(simulate_to_file(h, {temp("replicas_h.h5"), {}, "", false}), InputError);
  const Scene s = edited(box(2), {{"simulation.snapshot_every", 5.0, ""}});
  EXPECT_THROW(simulate_to_file(s, {temp("replicas_s.h5"), {}, "", false}), InputError);
}

// The scatter check on synthetic replicas of known truth: values drawn about one mean with their
// stated errors give chi2/dof within 4 of its standard deviation sqrt(2/dof) of 1 and pass; a
// scatter 1.5 times the stated errors (chi2/dof about 2.25) fails.
TEST(Replicas, ScatterCheckOnSyntheticReplicasOfKnownTruth) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> z;
  auto replicas = [&](double inflate) {
    std::vector<MeasuredProfiles> out(6);
    for (size_t k = 0; k < out.size(); ++k) {
      const double s = 0.01 * (1.0 + 0.3 * k);  // unequal errors, as replicas of unequal length
      for (const char* name : {"n", "T", "q_x"}) {
        MeasuredValue v;
        v.name = name;
        for (int i = 0; i < 40; ++i) {
          BlockEstimate e;
          e.value = 1.0 + i + inflate * s * z(rng), e.error = s;
          v.v.push_back(e);
        }
        out[k].profiles.push_back(v);
      }
    }
    return out;
  };
  const BalanceCheck ok = replica_scatter(replicas(1.0));
  EXPECT_EQ(ok.dof, 3 * 40 * 5);
  EXPECT_NEAR(ok.chi2_per_dof, 1.0, 4 * std::sqrt(2.0 / ok.dof));
  EXPECT_TRUE(ok.pass);
  const BalanceCheck wide = replica_scatter(replicas(1.5));
  EXPECT_GT(wide.chi2_per_dof, 1.0 + 4 * std::sqrt(2.0 / wide.dof));
  EXPECT_FALSE(wide.pass);
}
