// The stripe-width comparison averages over one fixed region: the stripes of [6, 10] and [-10, -6]
// cover exactly that range for dx = 0.5, 1, 2, 4 (Lx = 20), a range whose ends are not stripe edges
// is refused, and on one trajectory measured with two stripe widths the region's flux is the same
// number to round-off (a coarse stripe's sums are its fine stripes' sums), while q_outer, whose
// stripes are chosen by their centres, is not.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "coupling/compare/region_flux.hpp"
#include "coupling/runs/simulation_run.hpp"

using namespace granflux;

TEST(RegionFlux, OneRangeForEveryStripeWidth) {
  for (double dx : {0.5, 1.0, 2.0, 4.0}) {
    const StripeGrid g(20.0, static_cast<int>(std::lround(20.0 / dx)), false);
    const std::vector<int> k = region_stripes(g, 6.0, 10.0);
    ASSERT_EQ(k.size(), static_cast<size_t>(std::lround(8.0 / dx))) << dx;
    double covered = 0, lo = 10, hi = -10;
    for (int i : k) {
      covered += g.width();
      lo = std::min(lo, std::abs(g.centre(i)) - g.width() / 2);
      hi = std::max(hi, std::abs(g.centre(i)) + g.width() / 2);
    }
    EXPECT_NEAR(covered, 8.0, 1e-12) << dx;
    EXPECT_NEAR(lo, 6.0, 1e-12) << dx;
    EXPECT_NEAR(hi, 10.0, 1e-12) << dx;
  }
  // q_outer's range by contrast starts where its stripes do: at 7.5, 7, 8, 6 for those widths.
  for (const auto& [dx, from] :
       std::vector<std::pair<double, double>>{{0.5, 7.5}, {1, 7}, {2, 8}, {4, 6}})
    EXPECT_NEAR(
        q_outer_from(StripeGrid(20.0, static_cast<int>(std::lround(20.0 / dx)), false), 20.0), from,
        1e-12)
        << dx;
  const StripeGrid g(20.0, 10, false);
  EXPECT_THROW(region_stripes(g, 7.5, 10.0), InputError);  // q_outer's range at dx = 0.5
  EXPECT_THROW(region_stripes(g, 6.0, 11.0), InputError);
}

TEST(RegionFlux, OneTrajectoryGivesOneNumberAtEveryWidth) {
  auto run = [](double dx) {
    const Scene s = parse_scene(fmt::format("[system]\nN = 256\nLx = 20.0\nLy = 25.0\nalpha = 0.9\n"
                                            "[measure]\nobservers = \"paper\"\nstripe_width = {}\n",
                                            dx),
                                "region");
    return measure_in_memory(s, 200, 5, 64);
  };
  const RunData fine = run(1.0), coarse = run(4.0);
  const RegionFlux f = region_flux(fine, 6, 10), c = region_flux(coarse, 6, 10);
  EXPECT_EQ(f.stripes, 8);
  EXPECT_EQ(c.stripes, 2);
  ASSERT_GT(std::abs(f.value), 0);
  EXPECT_NEAR(c.value, f.value, 1e-10 * std::abs(f.value));
  EXPECT_NEAR(c.error, f.error, 1e-8 * f.error);
  // q_outer takes the stripes whose centres have |x| >= 3 Lx/8: [7, 10] at dx = 1, [6, 10] at dx
  // = 4.
  const double q1 = fine.profiles.global("q_outer")->v[0].value,
               q4 = coarse.profiles.global("q_outer")->v[0].value;
  EXPECT_NEAR(q4, c.value, 1e-10 * std::abs(c.value));
  EXPECT_GT(std::abs(q1 - q4), 1e-6 * std::abs(q4));
  EXPECT_NE(fine.profiles.global("q_outer")->description.find("|x| in [7, 10]"), std::string::npos)
      << fine.profiles.global("q_outer")->description;
}
