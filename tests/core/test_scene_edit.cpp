// Typed scene edits against the parser: an edit gives the scene a --set of the same value gives, is
// refused with the parser's one-line message, and to_toml (written from the fields) reads back to
// the same scene.
#include <gtest/gtest.h>

#include "continuum/steady_solution.hpp"
#include "core/error.hpp"
#include "core/scene_edit.hpp"

using namespace granflux;

namespace {
const char* kScene = R"(
[system]
N = 256
phi0 = 0.3
Ly = 25.0
alpha = 0.9
[walls.right]
v_drive = 0.05
[boundary]
family = "measured"
[measure]
observers = "paper"
histogram_stripes = [0, 3]
)";

Scene base() { return parse_scene(kScene, "edit.toml"); }
}  // namespace

TEST(SceneEdit, EditsGiveTheScenesOfTheSameSet) {
  const Scene typed = edited(base(), {{"system.alpha", 0.7, ""},
                                      {"boundary.T_left", 0.0123456789012345, ""},
                                      {"closure.name", std::string("garzo-dufty"), ""},
                                      {"solver.max_newton", 40L, ""}});
  const Scene set = parse_scene(kScene, "edit.toml",
                                {"system.alpha=0.7", "boundary.T_left=0.0123456789012345",
                                 "closure.name=\"garzo-dufty\"", "solver.max_newton=40"});
  EXPECT_EQ(to_toml(typed), to_toml(set));
  EXPECT_EQ(dynamics_difference(typed, set), "");
  EXPECT_EQ(typed.bc.T_left, 0.0123456789012345);
  EXPECT_EQ(typed.closure.name, "garzo-dufty");
  EXPECT_EQ(typed.solver.max_newton, 40);
  // Defaults that follow other keys follow the edit: the left drive is eps, the right one was
  // given.
  EXPECT_DOUBLE_EQ(typed.left.v_drive, 1 - 0.49);
  EXPECT_EQ(typed.right.v_drive, 0.05);
  EXPECT_EQ(typed.Lx, base().Lx);  // phi0 still sets Lx, to the bit
  // The edits are the scene's overrides: its echo re-read gives the same scene.
  ASSERT_EQ(typed.overrides.size(), 4u);
  EXPECT_EQ(typed.overrides[0].first, "system.alpha");
  EXPECT_EQ(typed.overrides[0].second, "0.7");
  std::vector<std::string> again;
  for (const auto& [k, v] : typed.overrides) again.push_back(k + "=" + v);
  EXPECT_EQ(to_toml(parse_scene(typed.text, typed.path, again)), to_toml(typed));
}

TEST(SceneEdit, RefusedWithTheParsersMessage) {
  for (const auto& [edit, words] : std::vector<std::pair<SceneEdit, std::vector<std::string>>>{
           {{"system.alpha", 1.5, ""}, {"system.alpha", "1.5", "(0, 1]"}},
           {{"solver.tol", 1L, ""}, {"solver.tol", "[1e-13, 1e-2]"}},
           {{"system.N", 2.5, ""}, {"system.N", "integer"}},
           {{"closure.chi", std::string("carnahan"), ""}, {"closure.chi", "carnahan", "henderson"}},
           {{"system.colour", std::string("red"), ""}, {"unknown key", "system.colour"}},
       }) {
    try {
      (void)edited(base(), {edit});
      ADD_FAILURE() << edit.key << " accepted";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      for (const auto& w : words)
        EXPECT_NE(msg.find(w), std::string::npos) << msg << " lacks " << w;
    }
  }
}

TEST(SceneEdit, TomlFromTheFieldsReadsBackToTheSameScene) {
  for (const Scene& s :
       {base(), edited(base(), "measure.stripe_width", 2.0), edited(base(), "system.Lx", 12.5)}) {
    const Scene back = parse_scene(to_toml(s), "back.toml");
    EXPECT_EQ(to_toml(back), to_toml(s));
    EXPECT_EQ(dynamics_difference(back, s), "");
    EXPECT_EQ(back.Lx, s.Lx);
    EXPECT_EQ(back.bc.x_left, s.bc.x_left);
    EXPECT_EQ(back.measure.histogram_stripes, s.measure.histogram_stripes);
  }
  // An edit of Lx replaces phi0 (and the reverse): the two are one choice, also when the edit is
  // re-read from the scene's overrides (a result file's /scene).
  const Scene given_lx =
      parse_scene("[system]\nN = 256\nLx = 20.0\nLy = 25.0\nalpha = 0.9\n", "lx.toml");
  const Scene to_phi0 = edited(given_lx, "system.phi0", 0.3);
  std::vector<std::string> sets;
  for (const auto& [k, v] : to_phi0.overrides) sets.push_back(k + "=" + v);
  EXPECT_EQ(parse_scene(to_phi0.text, to_phi0.path, sets).Lx, to_phi0.Lx);
  EXPECT_NEAR(to_phi0.phi0(), 0.3, 1e-15);
  EXPECT_EQ(edited(base(), "system.Lx", 12.5).Lx, 12.5);
  EXPECT_NEAR(edited(edited(base(), "system.Lx", 12.5), "system.phi0", 0.2).phi0(), 0.2, 1e-15);
  // A measured-family default (x_left = -Lx/4) follows an edit of Lx.
  EXPECT_EQ(edited(base(), "system.Lx", 12.5).bc.x_left, -12.5 / 4);
}

TEST(SceneEdit, AssignmentsAreTyped) {
  const auto one = [](const std::string& a) { return parse_assignment(a).at(0); };
  EXPECT_EQ(std::get<double>(one("system.alpha=0.8").value), 0.8);
  EXPECT_EQ(std::get<long>(one("system.N=100").value), 100);
  EXPECT_EQ(std::get<bool>(one("closure.mu=false").value), false);
  EXPECT_EQ(std::get<std::string>(one("closure.name=garzo-dufty").value),
            "garzo-dufty");  // bare string
  EXPECT_EQ(std::get<std::vector<std::string>>(one("measure.observers=[\"n\", \"T\"]").value),
            (std::vector<std::string>{"n", "T"}));
  const auto table = parse_assignment("walls.left={kind=\"thermal\", T=0.5}");
  ASSERT_EQ(table.size(), 2u);
  EXPECT_EQ(edited(base(), table).left.kind, WallKind::Thermal);
  EXPECT_EQ(toml_literal(std::string("garzo-dufty")), "\"garzo-dufty\"");
  EXPECT_EQ(toml_literal(std::string("a\"b")), "\"a\\\"b\"");
  EXPECT_EQ(toml_literal(std::vector<std::string>{"n", "T"}), "[\"n\", \"T\"]");
  EXPECT_EQ(toml_literal(2.0), "2.0");
  EXPECT_EQ(toml_literal(0.1), "0.1");
  EXPECT_EQ(toml_literal(1e-300), "1e-300");
  EXPECT_EQ(toml_literal(std::vector<long>{1, 2}), "[1, 2]");
  for (const KeyValue& v :
       std::vector<KeyValue>{true, 7L, 0.1, 1.0 / 3.0, -2.5e-17, std::string("x\ty\\"),
                             std::vector<std::string>{"n", "q_kin"}, std::vector<long>{0, 5}})
    EXPECT_EQ(one("k=" + toml_literal(v)).value, v)
        << toml_literal(v);  // every literal reads back exactly
  EXPECT_THROW(parse_assignment("=3"), InputError);
  EXPECT_THROW(parse_assignment("system..alpha=3"), InputError);
  EXPECT_THROW(parse_assignment("system.alpha=[1.0, 2.0]"), InputError);
}

TEST(SceneEdit, ScansSetIntegerKeysToIntegers) {
  const Scene s =
      parse_scene("[system]\nN = 256\nLx = 20.0\nLy = 25.0\nalpha = 0.9\n", "scan.toml");
  const ParameterScan scan = scan_parameter(s, "system.N", {200, 256});
  ASSERT_EQ(scan.points.size(), 2u);
  EXPECT_EQ(scan.points[0].scene().N, 200);
  EXPECT_EQ(scan.points[1].scene().N, 256);
  EXPECT_EQ(scan.failures, 0);
}
