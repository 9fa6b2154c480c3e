// Scene validation: every rejection names the key, the value and what is allowed.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/scene.hpp"

using namespace granflux;

namespace {
const char* kBase = R"(
[system]
N = 256
Lx = 20.0
Ly = 25.0
alpha = 0.9
)";

std::string error_of(const std::string& text, const std::vector<std::string>& o = {}) {
  try {
    parse_scene(text, "test.toml", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
void expect_error(const std::string& text, const std::vector<std::string>& must_contain,
                  const std::vector<std::string>& o = {}) {
  const std::string msg = error_of(text, o);
  ASSERT_FALSE(msg.empty()) << "accepted: " << text;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  for (const auto& s : must_contain)
    EXPECT_NE(msg.find(s), std::string::npos) << msg << " lacks " << s;
}
}  // namespace

TEST(Scene, DefaultsFollowThePapersScaling) {
  Scene s = parse_scene(kBase, "t");
  EXPECT_DOUBLE_EQ(s.left.v_drive, 1 - 0.81);
  EXPECT_DOUBLE_EQ(s.right.v_drive, 1 - 0.81);
  EXPECT_NEAR(s.phi0(), 256 * 3.141592653589793 / (4 * 20 * 25), 1e-15);
  EXPECT_EQ(s.closure.name, "jenkins-richman");
  EXPECT_EQ(s.solver.method, SolverMethod::Global);
}

TEST(Scene, RejectsOutOfRangeValues) {
  expect_error(std::string(kBase), {}, {"system.alpha=0"});
  expect_error(kBase, {"system.alpha", "1.5", "(0, 1]"}, {"system.alpha=1.5"});
  expect_error(kBase, {"system.N", "integer > 0"}, {"system.N=0"});
  expect_error(kBase, {"system.N", "-3"}, {"system.N=-3"});
  expect_error(kBase, {"system.Lx", "0.5", "> a = 1"}, {"system.Lx=0.5"});
  expect_error(kBase, {"system.Ly"}, {"system.Ly=1.0"});
  expect_error(kBase, {"phi0", "close packing"}, {"system.N=100000"});
  expect_error(kBase, {"walls.left.v_drive", ">= 0"}, {"walls.left.v_drive=-1"});
  expect_error(kBase, {"solver.tol"}, {"solver.tol=1"});
  expect_error(kBase, {"walls.right.T", "required"}, {"walls.right.kind=\"thermal\""});
}

TEST(Scene, RejectsUnknownKeysAndWrongTypes) {
  expect_error(std::string(kBase) + "foo = 1\n", {"unknown key", "system.foo"});
  expect_error(std::string(kBase) + "[bogus]\nx = 1\n", {"unknown key", "bogus"});
  expect_error(kBase, {"system.N", "must be an integer", "256.5"}, {"system.N=256.5"});
  expect_error(kBase, {"system.alpha", "must be a number"}, {"system.alpha=\"high\""});
  expect_error(kBase, {"closure.chi", "henderson, divergent"}, {"closure.chi=\"pade\""});
  expect_error(kBase, {"walls.left.kind", "sawtooth"}, {"walls.left.kind=\"wobbly\""});
  expect_error(kBase, {"periodic"}, {"walls.left.kind=\"periodic\""});
  expect_error("[system\nN = 3", {"TOML syntax error"});
  expect_error(kBase, {"--set", "KEY=VALUE"}, {"no-equals-sign"});
}

TEST(Scene, MissingFileIsAClearError) {
  try {
    load_scene("/nonexistent/scene.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.toml"), std::string::npos);
  }
}

TEST(Scene, OverridesApplyAndAreEchoed) {
  Scene s =
      parse_scene(kBase, "t", {"system.alpha=0.8", "walls.left.v_drive=0.5", "closure.mu=false"});
  EXPECT_DOUBLE_EQ(s.alpha, 0.8);
  EXPECT_DOUBLE_EQ(s.left.v_drive, 0.5);
  EXPECT_TRUE(s.left.v_drive_given);
  EXPECT_DOUBLE_EQ(s.right.v_drive, 1 - 0.64);
  EXPECT_FALSE(s.closure.mu);
  EXPECT_NE(s.echo().find("system.alpha = 0.8"), std::string::npos);
  EXPECT_NE(s.echo().find("N = 256"), std::string::npos);
}

TEST(Scene, Phi0SetsTheBoxLength) {
  const Scene s = parse_scene("[system]\nN = 256\nLy = 25.0\nphi0 = 0.1\nalpha = 0.9\n", "t");
  EXPECT_NEAR(s.Lx, 256 * 3.141592653589793 / (4 * 0.1 * 25.0), 1e-12);
  EXPECT_NEAR(s.phi0(), 0.1, 1e-15);
  expect_error("[system]\nN = 256\nLx = 20.0\nLy = 25.0\nphi0 = 0.2\nalpha = 0.9\n",
               {"system.Lx", "system.phi0", "both"});
  // A --set of one replaces the other: the later choice wins.
  EXPECT_NEAR(parse_scene(kBase, "t", {"system.phi0=0.2"}).phi0(), 0.2, 1e-15);
  EXPECT_EQ(parse_scene(kBase, "t", {"system.phi0=0.2", "system.Lx=30.0"}).Lx, 30.0);
  expect_error("[system]\nN = 256\nLy = 25.0\nphi0 = 0.95\nalpha = 0.9\n", {"system.phi0", "0.95"});
}

TEST(Scene, MeasureTableIsValidated) {
  const Scene s =
      parse_scene(std::string(kBase) + "[measure]\nobservers = \"paper\"\nwarmup = 100.0\n", "t");
  EXPECT_TRUE(s.measure.enabled);
  EXPECT_TRUE(s.measure.wants(StripeObserver::CollisionalFlux));
  EXPECT_FALSE(s.measure.wants(StripeObserver::NormalPressure));
  EXPECT_FALSE(s.measure.warmup_auto);
  EXPECT_DOUBLE_EQ(s.measure.warmup, 100.0);
  expect_error(std::string(kBase) + "[measure]\nobservers = [\"n\", \"kappa\"]\n",
               {"measure.observers", "kappa"});
  expect_error(std::string(kBase) + "[measure]\n", {"measure.observers", "required"});
  expect_error(std::string(kBase) + "[measure]\nobservers = \"all\"\nstripe_width = 30.0\n",
               {"measure.stripe_width", "30"});
  expect_error(std::string(kBase) + "[measure]\nobservers = \"all\"\nhistogram_stripes = [25]\n",
               {"measure.histogram_stripes", "25"});
}
