// Every wall family fitted to one run and compared (see bc_families.hpp).
#include "coupling/walls/bc_families.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "core/file_header.hpp"
#include "core/scene_edit.hpp"
#include "coupling/compare/compare.hpp"

namespace granflux {

namespace {

// exact-flux has nothing to fit: its chi^2 on the stripes a fit would use.
BcFit exact_flux_on_bulk(const Scene& scene, const Observed& obs, double bulk) {
  const auto t0 = std::chrono::steady_clock::now();
  BcFit r;
  r.fitted = edited(scene, "boundary.family", std::string("exact-flux"));
  const double chi2 = bulk_residuals(r, obs, bulk_fit_stripes(obs, scene.Lx, bulk));
  r.points = static_cast<int>(3 * r.x.size());
  if (r.points == 0)
    throw InputError(fmt::format("optimise-bc: no stripes in the bulk (--bulk {})", bulk));
  r.chi2_dof = chi2 / r.points;
  r.solves = 1;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace

FamilyComparison compare_families(const Scene& scene, const Observed& obs, double bulk,
                                  bool per_wall, double wall_layer) {
  FamilyComparison out;
  out.bulk = bulk, out.wall_layer = wall_layer;
  std::vector<BoundaryFamily> families = {BoundaryFamily::ExactFlux};
  for (BoundaryFamily f : fitted_families()) families.push_back(f);
  double best_aic = INFINITY;
  for (BoundaryFamily family : families) {
    FamilyFit ff;
    ff.fit.family = family;
    try {
      ff.fit = family == BoundaryFamily::ExactFlux
                   ? exact_flux_on_bulk(scene, obs, bulk)
                   : optimise_bc(scene, obs, family, bulk, per_wall);
      const Comparison c = compare_run(ff.fit.fitted, obs, wall_layer, 1000, false);
      ff.chi2_dof_all = c.chi2_dof_all, ff.wall_layer_share = c.wall_layer_share;
      const double k = static_cast<double>(ff.fit.values.size());
      ff.aic = ff.fit.chi2_dof * (ff.fit.points - k) + 2 * k;
      if (ff.aic < best_aic) best_aic = ff.aic, out.best = to_string(family);
    } catch (const InputError& e) {  // a family the data cannot identify: reported with its cause
      ff.error = e.what();
    } catch (const ComputeError& e) {  // no steady state along the fit
      ff.error = e.what();
    }
    out.families.push_back(std::move(ff));
  }
  if (out.best.empty())
    throw ComputeError("optimise-bc --family all: no family could be fitted: " +
                       out.families[0].error);
  return out;
}

ResultRecord FamilyComparison::record() const {
  ResultRecord r;
  // The HDF5 file holds these in its per-family groups (save), so the record is JSON and text only.
  auto add = [&r](const std::string& name, ResultValue v, const std::string& units,
                  const std::string& what) {
    r.add(name, std::move(v), units, what).in_h5 = false;
  };
  add("best", best, "", "best family (lowest chi^2 + 2k)");
  add("bulk", bulk, "1", "fitted fraction of the box");
  add("wall_layer", wall_layer, "a", "wall layer of the shares");
  for (const auto& f : families) {
    const std::string name = to_string(f.fit.family);
    const std::string p = "families." + name + ".";
    if (!f.error.empty()) {
      add(p + "error", f.error, "", name + ": not fitted");
      continue;
    }
    for (size_t i = 0; i < f.fit.names.size(); ++i) {
      add(p + "parameters." + f.fit.names[i] + ".value", f.fit.values[i], "",
          name + " " + f.fit.names[i]);
      add(p + "parameters." + f.fit.names[i] + ".error", f.fit.errors[i], "", "  error");
    }
    add(p + "chi2_dof_bulk", f.fit.chi2_dof, "1", name + " chi2/dof bulk");
    add(p + "chi2_dof_all", f.chi2_dof_all, "1", name + " chi2/dof whole box");
    add(p + "wall_layer_share", f.wall_layer_share, "1", name + " share of chi2 at the walls");
    add(p + "aic", f.aic, "1", name + " chi2 + 2k");
    add(p + "points", static_cast<long>(f.fit.points), "", name + " points");
  }
  return r;
}

void FamilyComparison::save(const std::string& path) const {
  H5File h(path, H5File::Mode::Create);
  for (const auto& f : families)
    if (to_string(f.fit.family) == best) write_scene_and_program(h, f.fit.fitted);
  h.group("/bc");
  h.attr("/bc", "best", best);
  h.attr("/bc", "bulk", bulk);
  h.attr("/bc", "wall_layer", wall_layer);
  for (const auto& f : families) {
    const std::string g = std::string("/bc/") + to_string(f.fit.family);
    h.group(g);
    if (!f.error.empty()) {
      h.attr(g, "error", f.error);
      continue;
    }
    h.write(g + "/x", f.fit.x, "a", "bulk stripe centres");
    h.write(g + "/residual_T", f.fit.residual_T, "1", "(measured - theory)/error");
    h.write(g + "/residual_n", f.fit.residual_n, "1", "(measured - theory)/error");
    h.write(g + "/residual_q", f.fit.residual_q, "1", "(measured - theory)/error");
    if (!f.fit.values.empty()) {
      h.write(g + "/values", f.fit.values);
      h.write(g + "/errors", f.fit.errors);
      h.attr(g, "parameters", fmt::format("{}", fmt::join(f.fit.names, ", ")));
    }
    f.fit.record().write_attributes(h, g);
    h.attr(g, "chi2_dof_all", f.chi2_dof_all);
    h.attr(g, "wall_layer_share", f.wall_layer_share);
    h.attr(g, "aic", f.aic);
  }
  h.commit();
}

}  // namespace granflux
