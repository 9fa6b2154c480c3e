// How fast the coupling is on the paper's Fig. 2 run (N = 256, Lx = 20, Ly = 25, alpha = 0.9): a
// run of 4e6 collisions is simulated here, then each coupling operation is timed (median of 5, wall
// clock): compare, the kappa-mu fit with its jackknife, optimise-bc for a 1- and a 2-parameter
// family, design.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>

#include "coupling/compare/compare.hpp"
#include "coupling/compare/transport_fit.hpp"
#include "coupling/runs/simulation_run.hpp"
#include "coupling/walls/bc_optimise.hpp"
#include "coupling/walls/drive_design.hpp"
#include "particles/measurement.hpp"

using namespace granflux;

namespace {
double median_seconds(const std::function<void()>& f) {
  std::vector<double> t;
  for (int i = 0; i < 5; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[2];
}
}  // namespace

int main() {
  const RunData run = measure_in_memory(parse_scene(R"(
[system]
N = 256
Lx = 20.0
Ly = 25.0
alpha = 0.9
[measure]
observers = ["n", "T", "q_kin", "q_int", "zeta", "p_xx"]
)",
                                                    "fig2"),
                                        1000, 20, 0, 4000000);
  const Observed obs = observed_from(run.profiles);
  fmt::print("Fig. 2 run: {} blocks\n", run.measurement->blocks().blocks());
  BcFit two, one;
  const double t_compare = median_seconds([&] { compare_run(run.scene, obs, 2.0); });
  const double t_fit = median_seconds([&] { fit_transport(run, "whole", 16); });
  const double t_one = median_seconds(
      [&] { one = optimise_bc(run.scene, obs, BoundaryFamily::FluxEfficiency, 0.8); });
  const double t_two = median_seconds(
      [&] { two = optimise_bc(run.scene, obs, BoundaryFamily::FluxEfficiency, 0.8, true); });
  const double t_temp =
      median_seconds([&] { optimise_bc(run.scene, obs, BoundaryFamily::Temperature, 0.8, true); });
  const double t_design = median_seconds([&] { design_drive(run.scene, "T0", 0.01); });
  fmt::print("{:<52} {:>10}\n", "operation", "seconds");
  fmt::print("{:<52} {:>10.4f}\n", "compare (jenkins-richman, stripe averages)", t_compare);
  fmt::print("{:<52} {:>10.4f}\n", "fit kappa, mu (whole box, jackknife of 16 groups)", t_fit);
  fmt::print("{:<52} {:>10.4f}   ({} solves)\n", "optimise-bc flux-efficiency, 1 parameter", t_one,
             one.solves);
  fmt::print("{:<52} {:>10.4f}   ({} solves; target < 1 s)\n",
             "optimise-bc flux-efficiency per wall, 2 parameters", t_two, two.solves);
  fmt::print("{:<52} {:>10.4f}\n", "optimise-bc temperature per wall, 2 parameters", t_temp);
  fmt::print("{:<52} {:>10.4f}\n", "design v_drive for T0 = 0.01", t_design);
  return 0;
}
