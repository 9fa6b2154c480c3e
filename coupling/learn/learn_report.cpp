// What `granflux learn` reports: the reduced curves beside the published closures, the summary
// record, and the file (/learnt: the model, the cross-validation of every candidate, the curves).
#include <fmt/format.h>

#include <cmath>

#include "continuum/closure_registry.hpp"
#include "continuum/enskog_sonine.hpp"
#include "core/file_header.hpp"
#include "core/h5file.hpp"
#include "core/units.hpp"
#include "coupling/learn/learn.hpp"

namespace granflux {

namespace {
constexpr const char* kPublished[] = {"jenkins-richman", "garzo-dufty", "elastic-enskog"};

// p*, zeta*, kappa*, mu* of a closure at phi (T = 1: the reduced values do not depend on T).
std::array<double, 4> reduced(const Closure& c, double phi) {
  const double n = number_density(phi);
  const Transport<double> t = c.transport(n, 1.0);
  const double k0 = kappa0(1.0);
  return {c.eos().pstar(phi), t.zeta / (-2 * std::sqrt(kPi) * n * n), t.kappa() / k0,
          t.mu * n / k0};
}
}  // namespace

std::vector<ReducedCurves> reduced_curves(const LearntModel& m, const std::vector<double>& alphas) {
  std::vector<ReducedCurves> out;
  for (double a : alphas) {
    ReducedCurves rc;
    rc.alpha = a;
    rc.closures = {"learnt"};
    std::vector<std::unique_ptr<Closure>> cs;
    ClosureParams p;
    p.alpha = a, p.chi = parse_choice<ChiKind>(m.chi, "/learnt chi");
    p.spec.chi = p.chi;
    p.spec.name = m.base;
    const auto base = make_closure(p);
    for (const char* name : kPublished) {
      p.spec.name = name;
      cs.push_back(make_closure(p)), rc.closures.push_back(name);
    }
    rc.value.assign(4, std::vector<std::vector<double>>(rc.closures.size()));
    rc.learnt_error.assign(4, {});
    const LearntFunction* fs[] = {&m.pstar, &m.zeta, &m.kappa, &m.mu};
    for (int i = 0; i <= 40; ++i) {
      const double phi = m.phi_lo + (m.phi_hi - m.phi_lo) * i / 40.0;
      rc.phi.push_back(phi);
      const auto b = reduced(*base, phi);
      for (int q = 0; q < 4; ++q) {
        double err = 0;
        const double f = m.value(*fs[q], phi, a, &err);
        rc.value[q][0].push_back(b[q] * (1 + f));
        rc.learnt_error[q].push_back(std::abs(b[q]) * err);
      }
      for (size_t c = 0; c < cs.size(); ++c) {
        const auto v = reduced(*cs[c], phi);
        for (int q = 0; q < 4; ++q) rc.value[q][c + 1].push_back(v[q]);
      }
    }
    out.push_back(rc);
  }
  return out;
}

ResultRecord LearnResult::record() const {
  ResultRecord r;
  r.add("base", model.base, "", "base closure corrected");
  r.add("runs", static_cast<long>(model.run_paths.size()), "", "runs learnt from");
  r.add("phi_lo", model.phi_lo, "1", "learnt phi range: from");
  r.add("phi_hi", model.phi_hi, "1", "learnt phi range: to");
  r.add("alpha_lo", model.alpha_lo, "1", "learnt alpha range: from");
  r.add("alpha_hi", model.alpha_hi, "1", "learnt alpha range: to");
  r.add("mu_from", model.mu_from, "", "mu");
  r.add("max_anisotropy", options.max_anisotropy, "1",
        "stripes with |T_xx/T_yy - 1| above this not learnt from");
  for (const LearntReport& rep : reports) {
    const CrossValidation& cv = rep.candidates[rep.chosen];
    const std::string n = rep.name;
    r.add(n + ".degree_phi", static_cast<long>(cv.basis.degree_phi), "",
          n + ": degree in phi (-1: no correction)");
    r.add(n + ".degree_alpha", static_cast<long>(cv.basis.degree_alpha), "",
          n + ": degree in alpha");
    r.add(n + ".parameters", static_cast<long>(rep.parameters), "", n + ": coefficients");
    r.add(n + ".points", static_cast<long>(rep.points), "", n + ": stripes fitted");
    r.add(n + ".dof", static_cast<long>(rep.dof()), "", n + ": degrees of freedom");
    r.add(n + ".chi2_dof", rep.chi2_dof(), "1", n + ": chi2/dof of the fit (estimated covariance)");
    r.add(n + ".cv_chi2_point", cv.points > 0 ? cv.chi2 / cv.points : 0.0, "1",
          n + ": held-out chi2 per stripe (cross-validation over runs)");
    if (rep.parameters > 0)
      r.add(n + ".errors_in_variables",
            std::string(rep.errors_in_variables ? "corrected"
                                                : "not corrected (regressor noise as large as "
                                                  "their signal: plain least squares)"),
            "", n + ": the fit's correction for the noise the regressors share with y");
    if (!rep.why.empty()) r.add(n + ".note", rep.why, "", n + ": note");
  }
  std::string skip;
  for (const auto& s : skipped) skip += (skip.empty() ? "" : "; ") + s;
  r.add("skipped", skip.empty() ? std::string("none") : skip, "", "runs given but not learnt from");
  r.add("seconds", seconds, "s", "time to read the runs and learn");
  return r;
}

void LearnResult::save(const std::string& path) const {
  H5File f(path, H5File::Mode::Create);
  write_program(f);
  model.write(f);
  f.group("/learnt/summary");
  record().write_attributes(f, "/learnt/summary");
  f.attr("/learnt/summary", "wall_layer", options.wall_layer);
  f.attr("/learnt/summary", "max_anisotropy", options.max_anisotropy);
  f.attr("/learnt/summary", "prior_width", options.prior_width);
  for (const LearntReport& rep : reports) {
    const std::string g = "/learnt/cross_validation/" + rep.name;
    std::vector<double> dp, da, mu, chi2;
    for (const auto& c : rep.candidates) {
      dp.push_back(c.basis.degree_phi), da.push_back(c.basis.degree_alpha);
      mu.push_back(c.basis.factors.size() > 1 && c.basis.factors[1] ? 1 : 0);
      chi2.push_back(c.points > 0 ? c.chi2 / c.points : 0);
    }
    f.write(g + "/degree_phi", dp, "1", "candidate: degree in phi (-1: none)");
    f.write(g + "/degree_alpha", da, "1", "candidate: degree in alpha");
    f.write(g + "/mu_learnt", mu, "1", "candidate: 1 if mu is corrected too");
    f.write(g + "/chi2_per_point", chi2, "1", "held-out chi2 per stripe");
    f.attr(g, "chosen", static_cast<long>(rep.chosen));
  }
  for (size_t i = 0; i < curves.size(); ++i) {
    const ReducedCurves& c = curves[i];
    const std::string g = fmt::format("/learnt/curves/alpha_{}", i);
    f.group(g);
    f.attr(g, "alpha", c.alpha);
    f.attr(g, "closures", c.closures);
    f.write(g + "/phi", c.phi, "1", "area fraction");
    for (int q = 0; q < 4; ++q) {
      for (size_t k = 0; k < c.closures.size(); ++k)
        f.write(fmt::format("{}/{}/{}", g, kReducedQuantities[q], c.closures[k]), c.value[q][k],
                "1");
      f.write(fmt::format("{}/{}/learnt_error", g, kReducedQuantities[q]), c.learnt_error[q], "1");
    }
  }
  f.commit();
}

}  // namespace granflux
