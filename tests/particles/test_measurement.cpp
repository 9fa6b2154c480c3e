// Measurements: the exact stripe splits, block-averaged error bars on a process with a known
// answer, equilibrium profiles (flat n and T, no flux, zeta = 0, Henderson p_xx, Maxwellian
// velocities), the sign and continuity of a conducted flux, the balances under sawtooth driving,
// and observers that never change the dynamics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/block_average.hpp"
#include "particles/engine.hpp"
#include "particles/measurement.hpp"
#include "particles/profiles.hpp"
#include "particles/rng.hpp"

using namespace granflux;

namespace {
constexpr double kPiHere = 3.14159265358979323846;
// Henderson's equation of state for elastic disks, written here independently of the code base.
double henderson_Z(double phi) {
  return 1.0 + 2.0 * phi * (1.0 - 7.0 * phi / 16.0) / ((1.0 - phi) * (1.0 - phi));
}

EngineConfig box(long N, double Lx, double Ly, double alpha, bool periodic, uint64_t seed = 5) {
  EngineConfig c;
  c.N = N, c.Lx = Lx, c.Ly = Ly, c.alpha = alpha, c.periodic_x = periodic;
  c.temperature = 1.0;
  c.seed = seed;
  return c;
}
MeasurementConfig all_observers(const EngineConfig& e, int stripes) {
  MeasurementConfig m;
  m.N = e.N, m.Lx = e.Lx, m.Ly = e.Ly, m.periodic = e.periodic_x, m.stripes = stripes;
  m.flight = m.collisional = true;
  m.v_left = e.left.kind == WallLawKind::Sawtooth ? e.left.v_drive : 0.0;
  m.v_right = e.right.kind == WallLawKind::Sawtooth ? e.right.v_drive : 0.0;
  return m;
}
// Warm-up of `warm` mean free times, then `blocks` blocks of `block` mean free times each.
MeasuredProfiles measure(Engine& e, Measurement& m, double warm, int blocks, double block,
                         bool symmetric) {
  e.run(warm * e.mean_free_time(), std::numeric_limits<long>::max());
  m.start(e);
  e.set_observer(&m);
  for (int b = 0; b < blocks; ++b) {
    e.run(e.time() + block * e.mean_free_time(), std::numeric_limits<long>::max());
    m.end_block(e);
  }
  e.set_observer(nullptr);
  return analyse_measurement(m, {symmetric, true});
}
double z(const BlockEstimate& e, double expect) { return (e.value - expect) / e.error; }
const BalanceCheck& check(const MeasuredProfiles& p, const std::string& name) {
  for (const auto& c : p.checks)
    if (c.name == name) return c;
  throw std::runtime_error("no check " + name);
}
}  // namespace

TEST(StripeGrid, FlightAcrossStripesGivesExactFractions) {
  const StripeGrid g(10.0, 10, false);  // stripes of width 1 on [-5, 5]
  std::vector<double> got(10, 0.0);
  g.split(-2.5, 1.0, [&](int k, double f) { got[k] += f; });  // 3.5 long: 0.5, 1, 1, 1 of it
  const double expect[10] = {0, 0, 0.5 / 3.5, 1 / 3.5, 1 / 3.5, 1 / 3.5, 0, 0, 0, 0};
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(got[k], expect[k], 1e-15) << k;
  FlightMoments fm(g);
  fm.flight(-2.5, 0.5, 2.0,
            7.0);  // from -2.5 to +1.0 in 7 time units: 1 unit in stripe 2, 2 in each next
  std::vector<double> out(fm.width());
  fm.flush(out.data());
  EXPECT_NEAR(out[FlightMoments::kMoments * 2 + FlightMoments::kTime], 1.0, 1e-14);
  for (int k = 3; k <= 5; ++k)
    EXPECT_NEAR(out[FlightMoments::kMoments * k + FlightMoments::kTime], 2.0, 1e-14);
  EXPECT_NEAR(out[FlightMoments::kMoments * 4 + FlightMoments::kEnergyFlux],
              2.0 * 0.5 * (0.25 + 4.0) * 0.5, 1e-14);
}

TEST(StripeGrid, CollisionSegmentSpreadsFluxAndSplitsDissipation) {
  const StripeGrid g(8.0, 8, true);  // periodic: a pair across x = +-4 wraps
  CollisionalTransfer ct(g);
  CollisionRecord c;
  c.xi = 3.75, c.rx = 0.75, c.xj = 3.0;  // segment [3.0, 3.75] inside stripe 7
  c.half_dE_difference = 0.2, c.half_dE_sum = -0.05, c.dpx_i = 0.4;
  ct.collision(c);
  c.xi = -3.8, c.rx = 0.8,
  c.xj = -4.6;  // segment [-4.6, -3.8]: 0.6 of it in stripe 7 (wrapped), 0.2 in 0
  ct.collision(c);
  std::vector<double> out(ct.width());
  ct.flush(out.data());
  auto at = [&](int k, int part) { return out[CollisionalTransfer::kParts * k + part]; };
  EXPECT_NEAR(at(7, CollisionalTransfer::kHeatFlux), 0.2 * 0.75 + 0.2 * 0.8 * 0.75, 1e-15);
  EXPECT_NEAR(at(0, CollisionalTransfer::kHeatFlux), 0.2 * 0.8 * 0.25, 1e-15);
  EXPECT_NEAR(at(0, CollisionalTransfer::kStress), 0.4 * 0.8 * 0.25, 1e-15);
  EXPECT_NEAR(at(7, CollisionalTransfer::kDissipation), 3 * -0.05,
              1e-15);  // 3.75, 3.0 and -4.6 wrapped
  EXPECT_NEAR(at(0, CollisionalTransfer::kDissipation), -0.05, 1e-15);  // -3.8
  double total = 0;
  for (int k = 0; k < 8; ++k) total += at(k, CollisionalTransfer::kEdgeDissipation);
  EXPECT_NEAR(total + out[ct.last_edge()], 4 * -0.05,
              1e-15);  // the hat weights conserve the deposit
}

// AR(1) process x' = rho x + noise: the error of the mean is known, sqrt(var/n (1+rho)/(1-rho)).
TEST(BlockAverage, RecoversTheErrorOfACorrelatedSeries) {
  for (double rho : {0.0, 0.9}) {
    const int n = 1 << 17;
    Rng rng(11);
    BlockSeries bs(1);
    double x = 0;
    for (int i = 0; i < n; ++i) {
      x = rho * x + rng.normal();
      bs.push(&x, 1.0);
    }
    const auto est =
        bs.analyse([](const double* r, double d, double* out) { out[0] = r[0] / d; }, 1)[0];
    const double exact = std::sqrt(1.0 / (1 - rho * rho) / n * (1 + rho) / (1 - rho));
    // The error of an error from B blocks is 1/sqrt(2(B-1)); allow 3 of them.
    const double tol = 3.0 / std::sqrt(2.0 * (est.blocks - 1));
    std::printf("rho = %.1f: error %.4g, exact %.4g, %d blocks, converged %d\n", rho, est.error,
                exact, est.blocks, est.converged);
    EXPECT_TRUE(est.converged);
    EXPECT_NEAR(est.error / exact, 1.0, tol);
    EXPECT_LT(std::abs(est.value) / exact, 4.0);
  }
}

TEST(Measurement, ElasticPeriodicEquilibrium) {
  const double phi = 0.3, Ly = 16.0;
  const long N = 200;
  const double Lx = N * kPiHere / (4 * phi * Ly);
  Engine e(box(N, Lx, Ly, 1.0, true));
  MeasurementConfig mc = all_observers(e.config(), 8);
  mc.histogram_stripes = {3};
  mc.histogram_bins = 20;
  mc.histogram_vmax = 4.0;
  Measurement m(mc);
  const MeasuredProfiles p = measure(e, m, 50, 256, 10, false);
  const double n0 = N / (Lx * Ly), T0 = e.kinetic_energy() / N;  // T is conserved exactly
  double chi2_n = 0, chi2_T = 0;
  for (int k = 0; k < 8; ++k) {
    chi2_n += std::pow(z(p.profile("n")->v[k], n0), 2);
    chi2_T += std::pow(z(p.profile("T")->v[k], T0), 2);
    for (const char* q : {"q_kin", "q_int", "q_x", "u_x", "u_y"})
      EXPECT_LT(std::abs(z(p.profile(q)->v[k], 0)), 4) << q;
    EXPECT_EQ(p.profile("zeta")->v[k].value, 0.0);  // alpha = 1: no collision dissipates anything
    const double pz = p.profile("p_xx")->v[k].value / (n0 * T0);
    const double err = p.profile("p_xx")->v[k].error / (n0 * T0);
    // Henderson is accurate to 0.2 % in Z at phi = 0.3 (docs/design.md §6): that allowance plus 4
    // error bars.
    EXPECT_LT(std::abs(pz - henderson_Z(phi)), 4 * err + 0.002 * henderson_Z(phi)) << k;
  }
  // chi2 with 8 dof (7 for n, whose stripes sum to N): the 99.9 % point is 26.1.
  EXPECT_LT(chi2_n, 26.1);
  EXPECT_LT(chi2_T, 26.1);
  std::printf("chi2: n %.2f, T %.2f (8 stripes)\n", chi2_n, chi2_T);
  // Velocities in equilibrium are Maxwellian with variance T in each component.
  const auto& h = p.histograms[0].v;
  double chi2_h = 0;
  for (int b = 0; b < 20; ++b) {
    const double lo = p.histogram_edges[b], hi = p.histogram_edges[b + 1];
    const double expect =
        0.5 * (std::erf(hi / std::sqrt(2 * T0)) - std::erf(lo / std::sqrt(2 * T0))) / (hi - lo);
    if (h[b].error > 0) chi2_h += std::pow(z(h[b], expect), 2);
  }
  EXPECT_LT(chi2_h, 45.3);  // 99.9 % point of chi2 with 20 dof
}

TEST(Measurement, ElasticWallsCarryNoFlux) {
  EngineConfig c = box(100, 16, 12, 1.0, false);
  Engine e(c);
  Measurement m(all_observers(c, 8));
  const MeasuredProfiles p = measure(e, m, 50, 256, 10, true);
  for (int k = 0; k < 8; ++k) EXPECT_LT(std::abs(z(p.profile("q_x")->v[k], 0)), 4) << k;
  EXPECT_TRUE(check(p, "momentum_flatness").pass);
  EXPECT_TRUE(check(p, "momentum_walls").pass);
}

TEST(Measurement, ThermalWallsConductFromHotToCold) {
  EngineConfig c = box(100, 16, 12, 1.0, false);
  c.left = {WallLawKind::Thermal, 0.0, 2.0};
  c.right = {WallLawKind::Thermal, 0.0, 1.0};
  Engine e(c);
  Measurement m(all_observers(c, 8));
  const MeasuredProfiles p = measure(e, m, 200, 256, 10, false);
  for (int k = 0; k < 8; ++k)
    EXPECT_GT(z(p.profile("q_x")->v[k], 0), 10) << k;  // hot (left) to cold
  // Elastic disks: zeta = 0, so q_x is the same in every stripe.
  EXPECT_TRUE(check(p, "energy_balance_stripes").pass)
      << check(p, "energy_balance_stripes").max_abs_z;
  EXPECT_TRUE(check(p, "energy_balance").pass);
  // Between the fully reachable stripes 1 to 6 (the outer two are partly beyond the disks' reach,
  // and a profile is an average over the whole stripe).
  const auto& q = p.profile("q_x")->v;
  for (int k = 1; k + 2 < 8; ++k) {
    const double d = q[k].value - q[k + 1].value, err = std::hypot(q[k].error, q[k + 1].error);
    EXPECT_LT(std::abs(d), 4 * err) << k;
  }
}

TEST(Measurement, SawtoothBalancesHold) {
  EngineConfig c = box(256, 20, 25, 0.9, false);
  c.left = c.right = {WallLawKind::Sawtooth, 1 - 0.81, 0.0};
  c.temperature = 0.005;
  c.tc = 1e-6;
  Engine e(c);
  Measurement m(all_observers(c, 10));
  const MeasuredProfiles p = measure(e, m, 2000, 256, 20, true);
  for (const auto& ch : p.checks) {
    std::printf("%-24s max|z| %.2f chi2/dof %.2f relative %.2e\n", ch.name.c_str(), ch.max_abs_z,
                ch.chi2_per_dof, ch.relative);
    EXPECT_TRUE(ch.pass) << ch.name;
  }
  // The global balance (v_L + v_R)/2 p_xx = -integral of zeta (docs/design.md §2) from independent
  // sums.
  double integral = 0;
  for (const auto& zk : p.profile("zeta")->v) integral += zk.value * p.grid.width();
  const auto& P = p.global("pressure")->v[0];
  EXPECT_LT(std::abs(0.19 * P.value + integral), 4 * 0.19 * P.error);
}

TEST(Measurement, ObserversNeverChangeTheDynamics) {
  EngineConfig c = box(256, 20, 25, 0.9, false);
  c.left = c.right = {WallLawKind::Sawtooth, 0.19, 0.0};
  c.temperature = 0.005;
  c.tc = 1e-6;
  Engine plain(c), observed(c);
  MeasurementConfig mc = all_observers(c, 20);
  mc.histogram_stripes = {0, 10};
  Measurement m(mc);
  m.start(observed);
  observed.set_observer(&m);
  for (int b = 0; b < 20; ++b) {
    const double t = plain.time() + 30 * plain.mean_free_time();
    plain.run(t, std::numeric_limits<long>::max());
    observed.run(t, std::numeric_limits<long>::max());
    m.end_block(observed);
  }
  EXPECT_GT(plain.totals().collisions, 100000);
  EXPECT_EQ(plain.state(), observed.state());
}

// A balance check's score on fixed residuals: z = value/error, chi2/dof = sum z^2 / dof.
TEST(BalanceCheckScore, TextbookChiSquarePerDegreeOfFreedom) {
  const std::vector<BlockEstimate> r = {
      {1.0, 1.0, 10, true}, {-2.0, 1.0, 10, true}, {0.5, 0.5, 10, true}};
  BalanceCheck c;
  score_check(c, r, 0);
  EXPECT_EQ(c.dof, 3);
  EXPECT_DOUBLE_EQ(c.chi2_per_dof, 6.0 / 3);
  EXPECT_DOUBLE_EQ(c.max_abs_z, 2.0);
  EXPECT_TRUE(c.pass);
  BalanceCheck d;  // a subtracted mean removes one degree of freedom
  score_check(d, r, 1);
  EXPECT_EQ(d.dof, 2);
  EXPECT_DOUBLE_EQ(d.chi2_per_dof, 6.0 / 2);
  BalanceCheck e;
  score_check(e, {{5.0, 1.0, 10, true}}, 0);
  EXPECT_FALSE(e.pass);  // |z| = 5 >= 4
}
