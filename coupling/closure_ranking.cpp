// Closure ranking (see closure_ranking.hpp).
#include "coupling/closure_ranking.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "continuum/closure_registry.hpp"
#include "core/error.hpp"
#include "coupling/compare.hpp"

namespace granflux {

double chi2_dof_error(const std::vector<double>& values, int points) {
  const size_t k = values.size();
  if (k == 0 || points <= 0) return 0;
  if (k == 1) {
    const double nu = points, chi2 = values[0] * nu;
    return std::sqrt(2.0 * std::max(2.0 * chi2 - nu, nu)) / nu;  // at least the central chi^2's sqrt(2/nu)
  }
  double mean = 0, ss = 0;
  for (double v : values) mean += v / static_cast<double>(k);
  for (double v : values) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(k - 1) / static_cast<double>(k));
}

std::vector<ClosureRank> rank_closures(const std::vector<std::string>& runs, double wall_layer,
                                       const std::string& boundary) {
  if (wall_layer < 0) throw InputError(fmt::format("--wall-layer {}: must be >= 0", wall_layer));
  std::vector<ClosureRank> rows;
  for (const auto& info : registered_closures()) {
    if (info.name == "constant") continue;
    ClosureRank r;
    r.name = info.name, r.status = info.status;
    int count = 0, points = 0;
    for (const auto& path : runs) {
      std::vector<std::string> o = {"closure.name=" + info.name};
      if (!boundary.empty()) o.push_back("boundary.family=\"" + boundary + "\"");
      const RunData run = load_run(path, o);
      try {
        const Comparison c = compare_run(run.scene, observed_from(run.profiles), wall_layer);
        r.chi2_dof_bulk += c.chi2_dof_bulk, r.worst_z_bulk = std::max(r.worst_z_bulk, c.worst_z_bulk), ++count;
        r.chi2_dof_runs.push_back(c.chi2_dof_bulk);
        points = c.points_bulk;
      } catch (const ComputeError& e) {
        r.error = e.what();
      }
    }
    if (count) r.chi2_dof_bulk /= count;
    r.chi2_dof_bulk_err = chi2_dof_error(r.chi2_dof_runs, points);
    r.error_from = count >= 2 ? "run-to-run scatter" : "noncentral chi2 (lower bound)";
    rows.push_back(r);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const ClosureRank& a, const ClosureRank& b) {
    if (a.error.empty() != b.error.empty()) return a.error.empty();
    return a.chi2_dof_bulk < b.chi2_dof_bulk;
  });
  return rows;
}

}  // namespace granflux
