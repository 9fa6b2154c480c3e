// Event-driven engine: conservation laws, the exact sawtooth identity, the hard-disk equation of
// state, reproducibility, and the inelastic-collapse guard.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "particles/engine.hpp"

using namespace granflux;

namespace {
EngineConfig box(long N, double Lx, double Ly, double alpha, bool periodic) {
  EngineConfig c;
  c.N = N;
  c.Lx = Lx;
  c.Ly = Ly;
  c.alpha = alpha;
  c.periodic_x = periodic;
  c.temperature = 1.0;
  c.seed = 7;
  return c;
}
// Henderson's equation of state for elastic disks, written here independently of the code base.
double henderson_Z(double phi) {
  return 1.0 + 2.0 * phi * (1.0 - 7.0 * phi / 16.0) / ((1.0 - phi) * (1.0 - phi));
}
}  // namespace

TEST(SawtoothWall, EnergyGainIsHalfDriveTimesMomentum) {
  Rng rng(3);
  for (int k = 0; k < 1000; ++k) {
    WallLaw w{WallLawKind::Sawtooth, 0.1 + rng.uniform(), 0.0};
    for (double inward : {1.0, -1.0}) {
      double vx = -inward * (0.01 + 3 * rng.uniform()), vy = rng.normal();
      const double vx0 = vx, vy0 = vy, e0 = 0.5 * (vx * vx + vy * vy);
      w.apply(inward, vx, vy, rng);
      EXPECT_EQ(vy, vy0);
      EXPECT_NEAR(vx, -vx0 + inward * w.v_drive, 1e-15);
      const double de = 0.5 * (vx * vx + vy * vy) - e0, dp = std::abs(vx - vx0);
      EXPECT_NEAR(de, 0.5 * w.v_drive * dp, 1e-12 * (1 + de));
      EXPECT_GT(inward * vx, 0.0);
    }
  }
}

TEST(Engine, ElasticWallsConserveEnergyOverAMillionCollisions) {
  EngineConfig c = box(400, 40, 25, 1.0, false);
  Engine e(c);
  e.run(std::numeric_limits<double>::infinity(), 1000000);
  EXPECT_EQ(e.totals().collisions, 1000000);
  const double E0 = e.initial_kinetic_energy();
  EXPECT_NEAR(e.recomputed_kinetic_energy(), E0, 1e-10 * E0);
  EXPECT_NEAR(e.kinetic_energy(), E0, 1e-10 * E0);
  EXPECT_GE(e.min_distance(), 1.0 - 1e-9);
}

// 40000 disks take more than 4 MiB, so the event loop prefetches buckets ahead; the dynamics must
// stay exact (energy, no overlap under --check) and a restored run must continue bit for bit.
TEST(Engine, LargeEngineWithLookAheadStaysExact) {
  EngineConfig c = box(40000, 200, 400, 1.0, true);  // phi = 0.39
  c.check = true;
  Engine a(c);
  ASSERT_GT(a.memory_bytes(), size_t{4} << 20);
  ASSERT_TRUE(a.look_ahead());
  a.run(std::numeric_limits<double>::infinity(), 100000);
  const std::vector<double> saved = a.state();
  a.run(std::numeric_limits<double>::infinity(), 200000);
  const double E0 = a.initial_kinetic_energy();
  EXPECT_NEAR(a.recomputed_kinetic_energy(), E0, 1e-10 * E0);
  Engine b(c);
  b.restore(saved);
  b.run(std::numeric_limits<double>::infinity(), 200000);
  EXPECT_EQ(a.state(), b.state());
}

// Runs a configuration twice, the second engine with `change` applied (a switch that may cost or
// save time but never alter the dynamics), and expects the same state.
template <class Change>
void expect_same_state(const EngineConfig& c, long collisions, Change change) {
  Engine a(c), b(c);
  change(b);
  a.run(std::numeric_limits<double>::infinity(), collisions);
  b.run(std::numeric_limits<double>::infinity(), collisions);
  EXPECT_EQ(a.state(), b.state());
}
EngineConfig small_driven_box(bool periodic) {
  EngineConfig c = box(256, 20, 25, periodic ? 1.0 : 0.9, periodic);
  c.left = c.right = {WallLawKind::Sawtooth, 0.19, 0.0};
  c.tc = 1e-5;
  return c;
}
// Cells of several diameters (n = 0.05), and a dense, strongly inelastic gas with TC collisions.
EngineConfig dilute_driven_box() {
  EngineConfig c = box(2000, 400, 100, 0.99, false);
  c.left = c.right = {WallLawKind::Sawtooth, 0.19, 0.0};
  c.temperature = 0.01;
  return c;
}
EngineConfig dense_driven_box() {
  EngineConfig c = box(400, 30, 25, 0.5, false);
  c.left = c.right = {WallLawKind::Sawtooth, 0.91, 0.0};
  c.tc = 1e-3;
  return c;
}

TEST(Engine, LookAheadChangesNoBit) {
  for (bool periodic : {false, true}) {
    const EngineConfig c = small_driven_box(periodic);
    ASSERT_FALSE(Engine(c).look_ahead());  // 256 disks stay in cache
    expect_same_state(c, 300000, [](Engine& e) { e.set_look_ahead(true); });
  }
}

// The look-ahead prefetches, per row of the 3 x 3 cells around a disk, the lines of its first and
// last column, which hold the middle one in dense grids (2 x 2 tiles) but not where an odd periodic
// grid wraps around, nor in dilute grids, whose cells start a line each. Every grid shape must have
// each cell an event reads on a prefetched line: odd and even, periodic and walled, cells of one
// diameter and of several.
TEST(Engine, LookAheadReachesEveryCellAnEventReads) {
  for (bool periodic : {false, true})
    for (double Lx : {20.0, 21.0, 9.0, 4.0})
      for (double Ly : {25.0, 23.0, 5.0}) {
        const long N = std::lround(0.3 * Lx * Ly);
        EXPECT_TRUE(Engine(box(N, Lx, Ly, 0.9, periodic)).look_ahead_covers_neighbourhoods())
            << "Lx = " << Lx << ", Ly = " << Ly << (periodic ? ", periodic" : ", walled");
      }
  EXPECT_TRUE(Engine(dilute_driven_box()).look_ahead_covers_neighbourhoods());
}

// Deferring the calendar's ring writes (on by itself beyond 1 MiB) may only delay a ticket, never
// lose or reorder an event: forced on in a small engine, the state must equal the run without it.
TEST(Engine, DeferredRingWritesChangeNoBit) {
  for (bool periodic : {false, true}) {
    const EngineConfig c = small_driven_box(periodic);
    ASSERT_FALSE(Engine(c).deferred_ring_writes());  // a ring of 256 lines stays in cache
    expect_same_state(c, 300000, [](Engine& e) { e.set_deferred_ring_writes(true); });
  }
}

// The pair test four candidates at a time (AVX2) does the scalar loop's operations in the same
// order, so with it off the state must be the same bits: walled and periodic, dense (candidate
// lists of several blocks, TC collisions) and dilute (cells of several diameters, lists of a few).
TEST(Engine, SimdPairTestChangesNoBit) {
  if (!Engine::simd_available()) GTEST_SKIP() << "the processor has no AVX2";
  const EngineConfig dilute = dilute_driven_box(), dense = dense_driven_box();
  for (const EngineConfig& c : {small_driven_box(false), small_driven_box(true), dilute, dense}) {
    ASSERT_TRUE(Engine(c).simd_pair_test());
    expect_same_state(c, 300000, [](Engine& e) { e.set_simd_pair_test(false); });
  }
}

// Leaving a pair to the partner that changes course first (see Engine::changes_course_before) only
// saves predictions: against the engine that predicts every pair, the same collisions happen at the
// same times, so positions agree to the rounding that the gas's chaos amplifies (1e-13 to 1e-9 at
// the times below; a missed or spurious collision moves disks by a fraction of a diameter). Walled
// and periodic, dilute (cells of several diameters) and dense.
TEST(Engine, LeavingPairsToPartnersKeepsEveryCollision) {
  struct Case {
    EngineConfig c;
    double t;
  };
  const EngineConfig dilute = dilute_driven_box(), dense = dense_driven_box();
  for (const Case& k : {Case{small_driven_box(false), 4.0}, Case{small_driven_box(true), 3.0},
                        Case{dilute, 100.0}, Case{dense, 3.0}}) {
    Engine a(k.c), b(k.c);
    b.set_leave_to_partner(false);
    a.run(k.t, 1L << 40);
    b.run(k.t, 1L << 40);
    EXPECT_GT(a.totals().collisions, 200);
    EXPECT_LT(a.totals().events, b.totals().events);  // the rule saved predictions
    EXPECT_EQ(a.totals().collisions, b.totals().collisions);
    double worst = 0;
    for (long i = 0; i < a.size(); ++i)
      worst = std::max({worst, std::abs(a.x(i) - b.x(i)), std::abs(a.y(i) - b.y(i)),
                        std::abs(a.vx(i) - b.vx(i)), std::abs(a.vy(i) - b.vy(i))});
    EXPECT_LT(worst, 1e-6) << "N = " << k.c.N;
  }
}

// The TC rule: a collision within tc of either disk's last one is elastic. With tc beyond the run
// only collisions of two disks that never collided before are inelastic, so at most N / 2, and
// exactly one among three disks; with tc far below every flight of a dilute gas none is elastic.
TEST(Engine, TcRuleMakesRepeatCollisionsElastic) {
  EngineConfig c = box(400, 30, 25, 0.5, false);  // phi0 = 0.42, driven
  c.left = c.right = {WallLawKind::Sawtooth, 0.91, 0.0};
  c.tc = 1e9;
  Engine e(c);
  e.run(std::numeric_limits<double>::infinity(), 100000);
  const long inelastic = e.totals().collisions - e.totals().elastic_tc_collisions;
  EXPECT_GE(inelastic, 1);
  EXPECT_LE(inelastic, 200);
  // Three disks in a periodic box, tc beyond the run: after the first collision every one involves
  // a disk that has collided, so exactly one is inelastic. Checking only one disk's clock makes
  // the third disk's first collision inelastic whenever that disk is the one whose event it is,
  // which a few seeds find.
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    EngineConfig three = box(3, 4, 4, 0.5, true);
    three.tc = 1e9;
    three.seed = seed;
    Engine g(three);
    g.run(std::numeric_limits<double>::infinity(), 200);
    EXPECT_EQ(g.totals().collisions, 200);
    EXPECT_EQ(g.totals().collisions - g.totals().elastic_tc_collisions, 1) << "seed " << seed;
  }
  // A dilute, weakly inelastic driven gas: no disk meets two others within 1e-12.
  c = box(100, 30, 25, 0.9, false);  // phi0 = 0.10
  c.left = c.right = {WallLawKind::Sawtooth, 0.91, 0.0};
  c.tc = 1e-12;
  Engine f(c);
  f.run(std::numeric_limits<double>::infinity(), 100000);
  EXPECT_EQ(f.totals().collisions, 100000);
  EXPECT_EQ(f.totals().elastic_tc_collisions, 0);
}

TEST(Engine, PeriodicBoxConservesMomentum) {
  EngineConfig c = box(300, 30, 30, 1.0, true);
  Engine e(c);
  double px0, py0, px, py;
  e.momentum(px0, py0);
  e.run(std::numeric_limits<double>::infinity(), 200000);
  e.momentum(px, py);
  EXPECT_NEAR(px, px0, 1e-9);
  EXPECT_NEAR(py, py0, 1e-9);
}

TEST(Engine, CheckModeFindsNoOverlap) {
  EngineConfig c = box(200, 20, 20, 0.8, false);
  c.left = {WallLawKind::Sawtooth, 0.36, 0.0};
  c.right = {WallLawKind::Sawtooth, 0.36, 0.0};
  c.tc = 1e-4;
  c.check = true;
  Engine e(c);
  EXPECT_NO_THROW(e.run(std::numeric_limits<double>::infinity(), 20000));
  EXPECT_GE(e.min_distance(), 1.0 - 1e-9);
}

// Boxes of fewer than four cells across a periodic direction (narrow channels, tiny boxes, and
// dilute gases whose wide cells leave three rows, as in Fig. 4 at Lx = 1000): a pair can meet
// through an image other than the nearest at prediction time. No overlap may ever appear, and an
// elastic box keeps its energy.
struct NarrowBox {
  long N;
  double Lx, Ly, alpha;
  bool periodic;
  long collisions;
};
class NarrowBoxes : public ::testing::TestWithParam<NarrowBox> {};
TEST_P(NarrowBoxes, NeverOverlap) {
  const NarrowBox b = GetParam();
  EngineConfig c = box(b.N, b.Lx, b.Ly, b.alpha, b.periodic);
  c.left = c.right = {WallLawKind::Sawtooth, 0.19, 0.0};
  c.temperature = 0.01;
  c.tc = 1e-6;
  c.check = true;
  Engine e(c);
  ASSERT_NO_THROW(e.run(std::numeric_limits<double>::infinity(), b.collisions));
  EXPECT_EQ(e.totals().collisions, b.collisions);
  EXPECT_GE(e.min_distance(), 1.0 - 1e-9);
  if (b.periodic && b.alpha == 1.0) {
    EXPECT_NEAR(e.recomputed_kinetic_energy() / e.initial_kinetic_energy(), 1.0, 1e-10);
  }
}
INSTANTIATE_TEST_SUITE_P(Engine, NarrowBoxes,
                         ::testing::Values(NarrowBox{4, 2.9, 2.9, 1.0, true, 200000},
                                           NarrowBox{6, 3.5, 2.5, 1.0, true, 200000},
                                           NarrowBox{40, 60, 2.2, 0.95, false, 200000},
                                           NarrowBox{30, 200, 20, 1.0, true, 200000},
                                           NarrowBox{256, 1000, 25, 0.99, false, 1000000}));

// Energy bookkeeping with driving and dissipation: E(t) - E(0) = wall input - collisional loss.
TEST(Engine, EnergyBookkeepingClosesToRoundOff) {
  EngineConfig c = box(256, 20, 25, 0.9, false);
  c.left = {WallLawKind::Sawtooth, 0.19, 0.0};
  c.right = {WallLawKind::Thermal, 0.0, 0.05};
  c.tc = 1e-5;
  Engine e(c);
  e.run(std::numeric_limits<double>::infinity(), 300000);
  const auto& t = e.totals();
  const double balance =
      e.initial_kinetic_energy() + t.wall_energy[0] + t.wall_energy[1] - t.collision_loss;
  EXPECT_NEAR(e.recomputed_kinetic_energy(), balance,
              1e-11 * (t.collision_loss + e.initial_kinetic_energy()));
  // The exact sawtooth identity summed over the run: energy in = (v_drive/2) momentum transferred.
  EXPECT_NEAR(t.wall_energy[0], 0.5 * 0.19 * t.wall_momentum[0], 1e-10 * t.wall_energy[0]);
}

TEST(Engine, SameSeedSameBits) {
  EngineConfig c = box(256, 20, 25, 0.9, false);
  c.left = c.right = {WallLawKind::Sawtooth, 0.19, 0.0};
  c.tc = 1e-5;
  Engine a(c), b(c);
  a.run(50.0, 1L << 40);
  b.run(50.0, 1L << 40);
  ASSERT_EQ(a.totals().collisions, b.totals().collisions);
  for (long i = 0; i < c.N; ++i) {
    ASSERT_EQ(a.x(i), b.x(i));
    ASSERT_EQ(a.vy(i), b.vy(i));
  }
  c.seed = 8;
  Engine d(c);
  d.run(50.0, 1L << 40);
  EXPECT_NE(a.x(0), d.x(0));
}

TEST(Engine, DenseStronglyInelasticNeedsTC) {
  EngineConfig c = box(400, 30, 25, 0.3, false);  // phi0 = 0.42
  c.left = c.right = {WallLawKind::Sawtooth, 0.91, 0.0};
  c.tc = 1e-3;
  Engine with(c);
  EXPECT_NO_THROW(with.run(std::numeric_limits<double>::infinity(), 400000));
  EXPECT_EQ(with.totals().collisions, 400000);
  c.tc = 0.0;
  Engine without(c);
  try {
    without.run(std::numeric_limits<double>::infinity(), 50000000);
    FAIL() << "no collapse detected";
  } catch (const ComputeError& e) {
    EXPECT_NE(std::string(e.what()).find("inelastic collapse"), std::string::npos) << e.what();
  }
}

// Virial pressure of elastic disks in a periodic box against Henderson's equation of state, with a
// block-averaged error bar: |z| < 4 and within 1 %.
class EquationOfState : public ::testing::TestWithParam<double> {};
TEST_P(EquationOfState, VirialPressureMatchesHenderson) {
  const double phi = GetParam();
  const long N = 1000;
  const double L = std::sqrt(N * 3.141592653589793 / (4 * phi));
  EngineConfig c = box(N, L, L, 1.0, true);
  Engine e(c);
  e.run(std::numeric_limits<double>::infinity(), 50 * N);  // equilibrate
  const int blocks = 20;
  std::vector<double> Z;
  for (int b = 0; b < blocks; ++b) {
    const auto t0 = e.totals();
    const double time0 = e.time();
    e.run(std::numeric_limits<double>::infinity(), t0.collisions + 100 * N);
    const auto& t1 = e.totals();
    const double dt = e.time() - time0;
    const double NT =
        (t1.kinetic_time_integral - t0.kinetic_time_integral) / dt;  // N T, time-averaged
    Z.push_back(1.0 + (t1.virial - t0.virial) / (2.0 * dt * NT));
  }
  double mean = 0, var = 0;
  for (double z : Z) mean += z / blocks;
  for (double z : Z) var += (z - mean) * (z - mean) / (blocks - 1);
  const double err = std::sqrt(var / blocks), expect = henderson_Z(phi);
  std::printf("phi = %.2f: Z = %.5f +- %.5f, Henderson %.5f (z = %.2f)\n", phi, mean, err, expect,
              (mean - expect) / err);
  // Henderson itself is accurate to 0.2 % in Z up to phi = 0.4 and 0.5 % at 0.5 (docs/design.md
  // §6).
  const double model_error = (phi <= 0.4 ? 0.002 : 0.005) * expect;
  EXPECT_LT(std::abs(mean - expect), 4 * err + model_error);
  EXPECT_LT(std::abs(mean - expect), 0.01 * expect);
}
// phi = 0.01 runs on the dilute grid (cells of 6.4 diameters with 64 slots).
INSTANTIATE_TEST_SUITE_P(Henderson, EquationOfState, ::testing::Values(0.01, 0.1, 0.3, 0.5));

// Homogeneous cooling in a periodic box ends with a clear message, never a hang.
TEST(Engine, CoolingWithoutInputStopsWithAMessage) {
  EngineConfig c = box(256, 20, 25, 0.9, true);
  c.tc = 1e-6;
  Engine e(c);
  try {
    e.run(std::numeric_limits<double>::infinity(), 100000000);
    FAIL() << "ran 1e8 collisions";
  } catch (const ComputeError& err) {
    const std::string m = err.what();
    EXPECT_TRUE(m.find("cooled") != std::string::npos ||
                m.find("time resolution") != std::string::npos)
        << m;
  }
}

// A restored state continues bit for bit like the run it was taken from, with and without the TC
// clocks (which are state only when TC is on).
TEST(Engine, RestoredStateContinuesBitForBit) {
  EngineConfig c = box(256, 20, 25, 0.9, false);
  c.left = {WallLawKind::Sawtooth, 0.19, 0.0};
  c.right = {WallLawKind::Thermal, 0.0, 0.02};  // exercises the random stream too
  for (double tc : {1e-5, 0.0}) {
    c.tc = tc;
    Engine a(c);
    a.run(40.0, 1L << 40);
    const std::vector<double> saved = a.state();
    a.run(80.0, 1L << 40);
    Engine b(c);
    b.restore(saved);
    b.run(80.0, 1L << 40);
    EXPECT_EQ(a.state(), b.state()) << "tc = " << tc;
    EXPECT_GT(b.totals().collisions, 0);
  }
  Engine a(c);
  a.run(10.0, 1L << 40);
  EngineConfig other = c;
  other.N = 200;
  Engine wrong(other);
  EXPECT_THROW(wrong.restore(a.state()), InputError);
  std::vector<double> old = a.state();
  old[0] = 3.0;  // the state version of the engine before the shared epoch
  try {
    a.restore(old);
    FAIL() << "restored a version-3 state";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("state version 3 is not supported"), std::string::npos)
        << err.what();
  }
}

// The disk record packs cell column and row in 29 bits: a box with more rows is refused by name.
// (Only the grid is built before the check, so the test is cheap.)
TEST(Engine, TooManyCellRowsIsAClearError) {
  try {
    Engine e(box(50000000, 1.5, 3e8, 1.0, false));
    FAIL() << "built an engine of 3e8 cell rows";
  } catch (const InputError& err) {
    const std::string m = err.what();
    EXPECT_NE(m.find("system.Ly = 300000000"), std::string::npos) << m;
    EXPECT_NE(m.find("29 bits"), std::string::npos) << m;
  }
}

// Long boxes in y (here 51472 cell rows, beyond 16 bits) run like any other.
TEST(Engine, ManyCellRowsRun) {
  EngineConfig c = box(20000, 2.0, 51472, 1.0, false);
  c.check = true;
  Engine e(c);
  e.run(std::numeric_limits<double>::infinity(), 200000);
  EXPECT_NEAR(e.recomputed_kinetic_energy(), e.initial_kinetic_energy(),
              1e-10 * e.initial_kinetic_energy());
}
