// Every dataset granflux writes, read back equal to what was in memory, on asymmetric boxes (a
// sawtooth wall left, a thermal one right, 20 stripes; a solve driven harder on the left), so that
// a swapped side, a shifted stripe, a lost unit or a re-analysis that differs from the run's own
// fails.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "continuum/steady_solution.hpp"
#include "core/file_header.hpp"
#include "core/h5file.hpp"
#include "core/scene_edit.hpp"
#include "coupling/compare/compare.hpp"
#include "coupling/compare/run_fit.hpp"
#include "coupling/runs/checkpoint.hpp"
#include "coupling/runs/run_data.hpp"
#include "coupling/runs/run_paths.hpp"
#include "coupling/runs/simulation_file.hpp"
#include "coupling/runs/simulation_run.hpp"
#include "coupling/runs/snapshot_file.hpp"
#include "particles/engine.hpp"
#include "particles/measurement.hpp"

using namespace granflux;

namespace {
void expect_same(const MeasuredValue& a, const MeasuredValue& b) {
  EXPECT_EQ(a.units, b.units) << a.name;
  EXPECT_EQ(a.description, b.description) << a.name;
  ASSERT_EQ(a.v.size(), b.v.size()) << a.name;
  for (size_t k = 0; k < a.v.size(); ++k) {
    EXPECT_EQ(a.v[k].value, b.v[k].value) << a.name << " [" << k << "]";
    EXPECT_EQ(a.v[k].error, b.v[k].error) << a.name << " [" << k << "]";
    EXPECT_EQ(a.v[k].blocks, b.v[k].blocks) << a.name << " [" << k << "]";
    EXPECT_EQ(a.v[k].converged, b.v[k].converged) << a.name << " [" << k << "]";
  }
}

// The summary's numbers as the attributes of `group`.
void expect_attributes(const H5File& f, const std::string& group, const ResultRecord& r) {
  int numbers = 0;
  for (const ResultItem& i : r.items()) {
    if (!i.in_h5) continue;
    const std::string name = i.h5_name.empty() ? i.name : i.h5_name;
    if (std::holds_alternative<std::string>(i.value)) {
      EXPECT_EQ(f.read_attr_string(group, name), std::get<std::string>(i.value)) << name;
    } else if (!std::holds_alternative<std::vector<double>>(i.value)) {
      const double v = r.number(i.name);
      if (!std::isfinite(v)) continue;
      EXPECT_EQ(f.read_attr_double(group, name), v) << name;
      ++numbers;
    }
  }
  EXPECT_GT(numbers, 5);
}

const char* kAsymmetricBox = R"([system]
N = 96
Lx = 14.0
Ly = 12.0
alpha = 0.85
[walls.left]
kind = "sawtooth"
v_drive = 0.4
[walls.right]
kind = "thermal"
T = 0.02
[simulation]
collisions = 40000
sample_interval = 0.5
snapshot_every = 20.0
seed = 7
[measure]
observers = "all"
stripe_width = 0.7
histogram_stripes = [1, 17]
warmup = 2.0
)";
}  // namespace

TEST(RoundTrip, RunFileReadsBackAsTheRunHeldIt) {
  const Scene s = parse_scene(kAsymmetricBox, "asymmetric");
  SimulationRun run(s);
  run.run();
  const SimulationResult res = run.result();
  ASSERT_TRUE(res.profiles);
  const std::string path = ::testing::TempDir() + "granflux_round_trip.h5";
  run.write(path, res);

  // The scene and the measurement, re-analysed from the stored blocks.
  const RunData back = load_run(path);
  EXPECT_EQ(dynamics_difference(back.scene, s), "");
  EXPECT_EQ(to_toml(back.scene), to_toml(s));
  const MeasuredProfiles &p = *res.profiles, &q = back.profiles;
  ASSERT_EQ(q.grid.size(), 20);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(q.grid.centre(k), p.grid.centre(k));
  EXPECT_EQ(q.accessible, p.accessible);
  EXPECT_EQ(q.duration, p.duration);
  EXPECT_EQ(q.blocks, p.blocks);
  EXPECT_EQ(q.fine_blocks_per_block, p.fine_blocks_per_block);
  for (auto set : {&MeasuredProfiles::profiles, &MeasuredProfiles::globals}) {
    ASSERT_EQ((q.*set).size(), (p.*set).size());
    for (size_t i = 0; i < (p.*set).size(); ++i) {
      EXPECT_EQ((q.*set)[i].name, (p.*set)[i].name);
      expect_same((q.*set)[i], (p.*set)[i]);
    }
  }
  ASSERT_EQ(q.checks.size(), p.checks.size());
  for (size_t i = 0; i < p.checks.size(); ++i) {
    EXPECT_EQ(q.checks[i].name, p.checks[i].name);
    EXPECT_EQ(q.checks[i].where, p.checks[i].where) << p.checks[i].name;
    EXPECT_EQ(q.checks[i].chi2_per_dof, p.checks[i].chi2_per_dof) << p.checks[i].name;
    EXPECT_EQ(q.checks[i].pass, p.checks[i].pass) << p.checks[i].name;
  }
  // The velocity histograms (the coupling does not read them back) and the count of unconverged
  // errors.
  const H5File f(path, H5File::Mode::Read);
  ASSERT_EQ(p.histograms.size(), 4u);  // v_x and v_y in stripes 1 and 17
  EXPECT_EQ(f.read("/observables/histograms/edges"), p.histogram_edges);
  for (const MeasuredValue& h : p.histograms) {
    const std::string g = "/observables/histograms/" + h.name;
    const std::vector<double> v = f.read(g + "/value"), e = f.read(g + "/error");
    ASSERT_EQ(v.size(), h.v.size()) << h.name;
    for (size_t b = 0; b < v.size(); ++b) {
      EXPECT_EQ(v[b], h.v[b].value) << h.name;
      EXPECT_EQ(e[b], h.v[b].error) << h.name;
    }
  }
  EXPECT_EQ(f.read_attr_double("/observables", "unconverged_error_bars"), p.unconverged);
  // The profiles' datasets are per stripe, in stripe order: n sums to the disks the stripes can
  // hold.
  const std::vector<double> n = f.read("/observables/n/value"),
                            centres = f.read("/observables/stripes/centres");
  ASSERT_EQ(n.size(), 20u);
  double disks = 0;
  for (int k = 0; k < 20; ++k) {
    EXPECT_EQ(n[k], p.profile("n")->v[k].value);
    EXPECT_EQ(centres[k], p.grid.centre(k));
    disks += n[k] * p.grid.width() * s.Ly;
  }
  EXPECT_NEAR(disks, s.N, 1e-9 * s.N);

  // The time series end where the engine is, each wall on its own side.
  const Engine& e = run.engine();
  const TimeSeries ts = read_series(f, run_paths::kTimeseries);
  ASSERT_GT(ts.time.size(), 10u);
  EXPECT_EQ(ts.time.back(), e.time());
  EXPECT_EQ(ts.ke.back(), e.kinetic_energy() / e.size());
  EXPECT_EQ(ts.collisions.back(), static_cast<double>(e.totals().collisions));
  EXPECT_EQ(ts.wall_left.back(), e.totals().wall_energy[0]);
  EXPECT_EQ(ts.wall_right.back(), e.totals().wall_energy[1]);
  EXPECT_NE(ts.wall_left.back(), ts.wall_right.back());
  EXPECT_EQ(ts.loss.back(), e.totals().collision_loss);

  // The checkpoint is the engine's state, and the summary is /simulation's attributes.
  const Checkpoint c = read_checkpoint(f, path);
  EXPECT_EQ(c.engine_state, e.state());
  EXPECT_EQ(c.time, e.time());
  EXPECT_EQ(c.collisions, e.totals().collisions);
  ASSERT_TRUE(c.has_measure);
  EXPECT_TRUE(c.measure.measuring);
  EXPECT_EQ(c.measure.state, run.measurement()->state());
  expect_attributes(f, run_paths::kSimulation, res.summary);

  // The snapshots: every disk, the box and the walls of this scene, at the times asked for.
  const SnapshotSeries snaps = read_snapshots(path);
  EXPECT_EQ(snaps.disks, static_cast<size_t>(s.N));
  EXPECT_EQ(snaps.Lx, s.Lx);
  EXPECT_EQ(snaps.Ly, s.Ly);
  EXPECT_EQ(snaps.left_wall, "sawtooth");
  EXPECT_EQ(snaps.right_wall, "thermal");
  ASSERT_GE(snaps.time.size(), 2u);
  for (size_t k = 1; k < snaps.time.size(); ++k)
    EXPECT_NEAR(snaps.time[k] - snaps.time[k - 1], 20.0, 1e-9);
}

TEST(RoundTrip, SolveFileHoldsTheSolutionOnItsMesh) {
  const Scene s = parse_scene(R"([system]
N = 256
Lx = 20.0
Ly = 25.0
alpha = 0.9
[walls.left]
v_drive = 0.25
[walls.right]
v_drive = 0.1
)",
                              "asymmetric-solve");
  const SteadySolution sol = SteadySolution::solve(s);
  ASSERT_TRUE(sol.converged()) << sol.cause();
  const std::string path = ::testing::TempDir() + "granflux_round_trip_solve.h5";
  sol.save(path);
  const H5File f(path, H5File::Mode::Read);
  EXPECT_EQ(dynamics_difference(read_scene(f, path), s), "");
  const Profiles& p = sol.profiles();
  const std::pair<const char*, const std::vector<double>*> fields[] = {
      {"x", &p.x},
      {"T", &p.T},
      {"n", &p.n},
      {"phi", &p.phi},
      {"q", &p.q},
      {"kappa", &p.kappa},
      {"kappa_kinetic", &p.kappa_kinetic},
      {"kappa_collisional", &p.kappa_collisional},
      {"mu", &p.mu},
      {"zeta", &p.zeta},
      {"kappa_eff", &p.kappa_eff}};
  for (const auto& [name, v] : fields)
    EXPECT_EQ(f.read(std::string("/continuum/profiles/") + name), *v) << name;
  // x runs from left to right and the harder-driven left side is the hotter one.
  const std::vector<double> x = f.read("/continuum/profiles/x"),
                            T = f.read("/continuum/profiles/T");
  EXPECT_LT(x.front(), x.back());
  EXPECT_GT(T.front(), T.back());
  EXPECT_EQ(f.read_attr_string("/continuum/profiles/T", "units"), "m v0^2");
  expect_attributes(f, "/continuum", sol.summary());
}

TEST(RoundTrip, CompareAndFitFilesHoldWhatWasComputed) {
  Scene s = parse_scene(R"([system]
N = 256
Lx = 20.0
Ly = 25.0
alpha = 0.9
[walls.left]
v_drive = 0.25
[walls.right]
v_drive = 0.12
[simulation]
collisions = 400000
[measure]
observers = "paper"
warmup = 200.0
)",
                        "asymmetric-compare");
  SimulationRun sim(s);
  sim.run();
  const std::string run_path = ::testing::TempDir() + "granflux_round_trip_cmp_run.h5";
  sim.write(run_path, sim.result());
  const RunData run = load_run(run_path);
  const Observed obs = observed_with_samples(run);
  const Comparison c = compare_run(run.scene, obs, 2.0);
  const std::string cmp = ::testing::TempDir() + "granflux_round_trip_cmp.h5";
  save_comparisons(cmp, run.scene, run_path, 2.0, {c});
  {
    const H5File f(cmp, H5File::Mode::Read);
    const std::string g = "/compare/" + c.closure;
    EXPECT_EQ(f.read(g + "/x"), c.x);
    for (const FieldComparison& fc : c.fields) {
      EXPECT_EQ(f.read(g + "/" + fc.name + "/measured"), fc.measured) << fc.name;
      EXPECT_EQ(f.read(g + "/" + fc.name + "/error"), fc.error) << fc.name;
      EXPECT_EQ(f.read(g + "/" + fc.name + "/theory"), fc.theory) << fc.name;
      EXPECT_EQ(f.read(g + "/" + fc.name + "/z"), fc.z) << fc.name;
      EXPECT_EQ(f.read_attr_double(g + "/" + fc.name, "p_value"), fc.bulk_test.p_value) << fc.name;
    }
    // The measured T is the run's, stripe by stripe, and the hotter side is the harder-driven left.
    const std::vector<double> T = f.read(g + "/T/measured");
    ASSERT_EQ(T.size(), obs.T.size());
    for (size_t k = 0; k < T.size(); ++k) EXPECT_EQ(T[k], obs.T[k]);
    EXPECT_GT(T.front(), T.back());
    expect_attributes(f, g, c.record());
  }
  const RunFit fit = fit_run(run, 16, "");
  const std::string fit_path = ::testing::TempDir() + "granflux_round_trip_fit.h5";
  fit.save(fit_path);
  const H5File f(fit_path, H5File::Mode::Read);
  EXPECT_EQ(f.read("/fit/x"), fit.x);
  ASSERT_FALSE(fit.fits.empty());
  for (const TransportFit& t : fit.fits) {
    const std::string g = "/fit/" + t.region;
    EXPECT_EQ(f.read(g + "/kappa"), (std::vector<double>{t.kappa, t.kappa_err, t.kappa_jk_err}))
        << t.region;
    EXPECT_EQ(f.read(g + "/mu"), (std::vector<double>{t.mu, t.mu_err, t.mu_jk_err})) << t.region;
    EXPECT_EQ(f.read_attr_double(g, "chi2_dof"), t.chi2_dof) << t.region;
  }
}
