// The measured boundary family on real runs: between inner points the closures are tested without
// the wall layer. Near the elastic limit (alpha = 0.99) the bulk misfit of the exact-flux theory is
// the wall layer's: with the run's own T at +-Lx/4 and its disks in between, chi^2/dof of T falls
// to the order of one, and the predicted pressure meets the measured one within a few error bars.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/scene_edit.hpp"
#include "coupling/compare/compare.hpp"
#include "coupling/runs/simulation_run.hpp"

using namespace granflux;

namespace {
RunData fig2_run(const char* alpha) {
  const Scene s = parse_scene(fmt::format("[system]\nN = 256\nLx = 20.0\nLy = 25.0\nalpha = {}\n"
                                          "[measure]\nobservers = \"paper\"\nwarmup = 2000.0\n",
                                          alpha),
                              "measured-family");
  return measure_in_memory(s, 2000, 20, 256);
}
const FieldComparison& field(const Comparison& c, const std::string& name) {
  for (const auto& f : c.fields)
    if (f.name == name) return f;
  throw std::logic_error(name);
}
}  // namespace

TEST(MeasuredFamily, RemovesTheWallLayerNearTheElasticLimit) {
  const RunData run = fig2_run("0.99");
  const Observed obs = observed_from(run.profiles);
  const Comparison wall = compare_run(run.scene, obs, 2.0);
  const Comparison inner =
      compare_run(with_overrides(run.scene, {"boundary.family=\"measured\""}), obs, 2.0);
  const double chi_wall = field(wall, "T").chi2_dof_bulk,
               chi_inner = field(inner, "T").chi2_dof_bulk;
  std::printf("alpha = 0.99, jenkins-richman, bulk chi2/dof of T: exact-flux %.3g, measured %.3g\n",
              chi_wall, chi_inner);
  EXPECT_GT(chi_wall, 20.0);
  // 10 stripes: chi^2/dof below 3 has probability 0.999 for a right theory with honest errors.
  EXPECT_LT(chi_inner, 3.0);
  const double z_P =
      (inner.P_theory - inner.P_measured) / std::hypot(inner.P_measured_err, inner.P_theory_err);
  EXPECT_LT(std::abs(z_P), 4.0) << inner.P_theory << " " << inner.P_measured;
  // Moving the ends to +-Lx/8 keeps the test self-consistent: the closure still passes.
  const Comparison eighth =
      compare_run(with_overrides(run.scene, {"boundary.family=\"measured\"", "boundary.x_left=-2.5",
                                             "boundary.x_right=2.5"}),
                  obs, 2.0);
  EXPECT_LT(field(eighth, "T").chi2_dof_bulk, 3.5);
}
