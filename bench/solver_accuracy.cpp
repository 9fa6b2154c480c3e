// What accuracy costs in time (continuum half): true error (against a global solve 1000x tighter)
// next to median solver CPU time, per method and tolerance, on the paper's Fig. 2 scene and a hard
// case; then a warm-started continuation over 100 values of alpha. Prints a table and writes CSV.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "continuum/closure_registry.hpp"
#include "continuum/diagnostics.hpp"
#include "continuum/steady_solution.hpp"

using namespace granflux;

namespace {
Scene scene(const std::vector<std::string>& o) {
  return parse_scene("[system]\nN = 256\nLx = 20.0\nLy = 25.0\nalpha = 0.9\n", "bench", o);
}
struct Summary {
  double P, Tc, Tw;
};
Summary summarise(const Scene& s, const SolveReport& r) {
  const Diagnostics d = SteadySolution(s, r).diagnostics();
  return {r.pressure, d.T_center, d.T_wall_left};
}
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
}  // namespace

int main(int argc, char** argv) {
  // Default: out/ (ignored by git), created if missing.
  const std::string csv_path = argc > 1 ? argv[1] : "out/solver_accuracy.csv";
  if (argc <= 1) std::filesystem::create_directories("out");
  FILE* csv = std::fopen(csv_path.c_str(), "w");
  if (!csv) {
    fmt::print(stderr, "cannot write {}\n", csv_path);
    return 2;
  }
  fmt::print(csv, "case,method,tol,error,error_estimate,median_seconds,intervals_or_segments\n");
  struct Case {
    std::string name;
    std::vector<std::string> overrides;
    std::vector<double> tols;
  };
  const std::vector<Case> cases = {{"fig2", {}, {1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10}},
                                   {"hard_alpha0.6_phi0.4_divergent_chi",
                                    {"system.alpha=0.6", "closure.chi=\"divergent\""},
                                    {1e-3, 1e-4, 1e-5}}};
  fmt::print("{:<36} {:<9} {:>7} {:>10} {:>10} {:>12} {:>8}\n", "case", "method", "tol", "error",
             "estimate", "median_ms", "mesh");
  for (const Case& c : cases) {
    Scene s = scene(c.overrides);
    s.solver.max_intervals = 1000000;
    Scene sr = s;
    sr.solver.tol = std::max(1e-12, 1e-3 * *std::min_element(c.tols.begin(), c.tols.end()));
    SolveReport ref = solve_steady(sr);
    if (!ref.converged) {
      fmt::print("{}: reference solve failed: {}\n", c.name, ref.error);
      continue;
    }
    const Summary rs = summarise(s, ref);
    // Every timed solve starts cold, as a user's first solve of a scene does.
    for (const std::string method : {"global", "shooting"})
      for (double tol : c.tols) {
        Scene o = s;
        o.solver.method = parse_choice<SolverMethod>(method, "method");
        o.solver.tol = tol;
        std::vector<double> times;
        SolveReport r;
        const int reps = method == "global" ? 15 : 3;
        for (int k = 0; k < reps; ++k) {
          r = solve_steady(o);
          times.push_back(r.solver_seconds);
          if (!r.converged || times.back() > 5.0) break;
        }
        std::sort(times.begin(), times.end());
        const double med = times[times.size() / 2];
        if (!r.converged) {
          fmt::print("{:<36} {:<9} {:>7.0e} failed: {}\n", c.name, method, tol,
                     r.error.substr(0, 100));
          continue;
        }
        const Summary sm = summarise(s, r);
        const double err = std::max({rel(sm.P, rs.P), rel(sm.Tc, rs.Tc), rel(sm.Tw, rs.Tw)});
        const int mesh = method == "global" ? r.intervals : r.segments;
        fmt::print("{:<36} {:<9} {:>7.0e} {:>10.2e} {:>10.2e} {:>12.3f} {:>8}\n", c.name, method,
                   tol, err, r.error_estimate.max(), 1e3 * med, mesh);
        fmt::print(csv, "{},{},{:.0e},{:.6e},{:.6e},{:.6e},{}\n", c.name, method, tol, err,
                   r.error_estimate.max(), med, mesh);
      }
  }
  std::fclose(csv);

  // Continuation: 100 alphas, each warm-started from the previous solution (global method).
  struct Path {
    double alpha_end;
    const char* chi;
  };
  for (const Path& path :
       {Path{0.7, "henderson"}, Path{0.6, "henderson"}, Path{0.6, "divergent"}}) {
    const double alpha_end = path.alpha_end;
    Scene s = scene({"solver.tol=1e-6", fmt::format("closure.chi=\"{}\"", path.chi)});
    std::vector<double> runs;
    int failed = 0;
    for (int rep = 0; rep < 5; ++rep) {
      Guess warm;
      failed = 0;
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < 100; ++i) {
        const double a = 0.995 + (alpha_end - 0.995) * i / 99.0;
        Scene si = with_alpha(s, a);
        SolveReport r = solve_steady(si, warm.empty() ? nullptr : &warm);
        if (r.converged)
          warm = r.guess;
        else
          ++failed;
      }
      runs.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(runs.begin(), runs.end());
    const double sec = runs[runs.size() / 2];
    fmt::print(
        "continuation: 100 alphas 0.995 -> {} (Fig. 2 geometry, {} chi, tol 1e-6, warm starts): "
        "{:.1f} ms "
        "total (median of 5), {} points without a solution\n",
        alpha_end, path.chi, 1e3 * sec, failed);
  }
  fmt::print("wrote {}\n", csv_path);
  return 0;
}
