// Closure ranking (see closure_ranking.hpp).
#include "coupling/compare/closure_ranking.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "continuum/closure_registry.hpp"
#include "continuum/learnt_model.hpp"
#include "core/error.hpp"
#include "coupling/compare/compare.hpp"
#include "coupling/compare/local_eos.hpp"
#include "coupling/learn/learn_data.hpp"

namespace granflux {

double chi2_dof_error(const std::vector<double>& values, int points) {
  const size_t k = values.size();
  if (k == 0 || points <= 0) return 0;
  if (k == 1) {
    const double nu = points, chi2 = values[0] * nu;
    return std::sqrt(2.0 * std::max(2.0 * chi2 - nu, nu)) /
           nu;  // at least the central chi^2's sqrt(2/nu)
  }
  double mean = 0, ss = 0;
  for (double v : values) mean += v / static_cast<double>(k);
  for (double v : values) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(k - 1) / static_cast<double>(k));
}

std::vector<ClosureRank> rank_closures(const std::vector<std::string>& runs, double wall_layer,
                                       std::optional<BoundaryFamily> boundary, int groups,
                                       const std::string& eos,
                                       const std::vector<std::string>& extra) {
  if (wall_layer < 0) throw InputError(fmt::format("--wall-layer {}: must be >= 0", wall_layer));
  std::vector<ClosureInfo> closures;
  for (const auto& info : registered_closures())
    if (info.name != "constant") closures.push_back(info);
  for (const auto& name : extra) {
    if (name == "constant")
      throw InputError("--closure constant: it needs fitted numbers (granflux fit), not ranked");
    if (std::any_of(closures.begin(), closures.end(),
                    [&](const ClosureInfo& c) { return c.name == name; }))
      continue;
    ClosureInfo info{name, "", ""};
    if (is_learnt(name)) {
      const LearntModel m = LearntModel::read(name.substr(name.find(':') + 1));
      for (const auto& path : runs)
        if (m.learnt_from(run_fingerprint(load_run(path).scene)))
          throw InputError(fmt::format(
              "--closure {}: it was learnt from {} (same scene and seed); a learnt closure is "
              "judged only on runs it was not learnt from",
              name, path));
      info.status = fmt::format("learnt from {} runs ({} corrected)", m.run_paths.size(), m.base);
    } else {
      ClosureParams p;
      p.spec.name = name;
      info.status = make_closure(p)->status();
    }
    closures.push_back(info);
  }
  std::vector<ClosureRank> rows;
  std::vector<std::vector<Chi2Result>> tests, eos_tests;
  std::vector<double> amp_w, amp_wy;
  for (const auto& info : closures) {
    rows.push_back({}), tests.emplace_back(), eos_tests.emplace_back(), amp_w.push_back(0),
        amp_wy.push_back(0);
    rows.back().name = info.name, rows.back().status = info.status;
  }
  std::vector<int> points(rows.size(), 0), raw_runs(rows.size(), 0);
  for (const auto& path : runs) {
    const RunData run = load_run(path);
    const Observed obs = observed_with_samples(run, groups);
    for (size_t i = 0; i < rows.size(); ++i) {
      ClosureRank& r = rows[i];
      std::vector<SceneEdit> o = {{"closure.name", r.name, ""}};
      if (boundary) o.push_back({"boundary.family", std::string(to_string(*boundary)), ""});
      if (!eos.empty()) o.push_back({"closure.eos", eos, ""});
      try {
        const Scene scene = theory_scene(run, o);
        if (!obs.p.empty()) {
          const LocalEosTest e = local_eos_test(scene, obs, wall_layer);
          r.eos_from = e.eos_from;
          eos_tests[i].push_back(e.test);
          if (e.amplitude_err > 0)
            amp_w[i] += std::pow(e.amplitude_err, -2),
                amp_wy[i] += e.amplitude * std::pow(e.amplitude_err, -2);
        }
        const Comparison c = compare_run(scene, obs, wall_layer);
        r.worst_z_bulk = std::max(r.worst_z_bulk, c.worst_z_bulk);
        r.chi2_dof_runs.push_back(c.chi2_dof_bulk);
        if (c.bulk_test.dof > 0)
          r.chi2_raw_dof += c.bulk_test.chi2_raw / c.bulk_test.dof, ++raw_runs[i];
        r.p_value_runs.push_back(c.p_value()),
            r.kappa_resolution_runs.push_back(c.kappa_resolution());
        tests[i].push_back(c.bulk_test);
        points[i] = c.bulk_test.dof;
      } catch (const ComputeError& e) {
        r.error = e.what();
      }
    }
  }
  for (size_t i = 0; i < rows.size(); ++i) {
    ClosureRank& r = rows[i];
    for (double v : r.chi2_dof_runs)
      r.chi2_dof_bulk += v / static_cast<double>(r.chi2_dof_runs.size());
    if (raw_runs[i] > 0) r.chi2_raw_dof /= raw_runs[i];
    r.chi2_dof_bulk_err = chi2_dof_error(r.chi2_dof_runs, points[i]);
    r.error_from =
        r.chi2_dof_runs.size() >= 2 ? "run-to-run scatter" : "noncentral chi2 (lower bound)";
    const Chi2Result all = combine_tests(tests[i]);
    r.p_value = all.p_value, r.kappa_resolution = all.resolution, r.dof = all.dof;
    r.verdict = verdict(all);
    if (!eos_tests[i].empty()) {
      r.eos = combine_tests(eos_tests[i]);
      r.eos_verdict = verdict(r.eos, "p* - 1");
      if (amp_w[i] > 0)
        r.eos_amplitude = amp_wy[i] / amp_w[i], r.eos_amplitude_err = 1 / std::sqrt(amp_w[i]);
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const ClosureRank& a, const ClosureRank& b) {
    if (a.error.empty() != b.error.empty()) return a.error.empty();
    return a.chi2_dof_bulk < b.chi2_dof_bulk;
  });
  return rows;
}

}  // namespace granflux
