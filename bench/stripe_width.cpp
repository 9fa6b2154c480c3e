// The stripe width's bias on one fixed region: for runs of the same scene at different
// measure.stripe_width, the heat flux towards the centre averaged over exactly the same x-range
// (coupling/compare/region_flux.hpp), by default the outermost stripe of the coarsest run and its
// mirror, with jackknife errors, beside q_outer, whose stripes are chosen by their centres
// (|x| >= 3Lx/8), so that its range [outer_from, Lx/2] moves with the width.
// One line per run: dx a b stripes q_region error q_outer q_outer_error outer_from.
//   ./build/release/bench/bench_stripe_width RUN.h5... [--region A B]
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "coupling/compare/region_flux.hpp"

using namespace granflux;

int main(int argc, char** argv) {
  std::vector<std::string> paths;
  double a = -1, b = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--region" && i + 2 < argc)
      a = std::stod(argv[++i]), b = std::stod(argv[++i]);
    else
      paths.push_back(s);
  }
  if (paths.empty()) {
    fmt::print(stderr, "usage: bench_stripe_width RUN.h5... [--region A B]\n");
    return 2;
  }
  try {
    std::vector<RunData> runs;
    double widest = 0;
    for (const auto& p : paths) {
      runs.push_back(load_run(p));
      widest = std::max(widest, runs.back().profiles.grid.width());
    }
    if (a < 0) b = runs[0].scene.Lx / 2, a = b - widest;
    fmt::print("dx a b stripes q_region error q_outer q_outer_error outer_from\n");
    for (const RunData& r : runs) {
      const RegionFlux f = region_flux(r, a, b);
      const StripeGrid& g = r.profiles.grid;
      const double from = q_outer_from(g, r.scene.Lx);
      const BlockEstimate& o = r.profiles.global("q_outer")->v[0];
      fmt::print("{:.6g} {:.6g} {:.6g} {} {:.10g} {:.6g} {:.10g} {:.6g} {:.6g}\n", g.width(), f.a,
                 f.b, f.stripes, f.value, f.error, o.value, o.error, from);
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "bench_stripe_width: {}\n", e.what());
    return 1;
  }
  return 0;
}
