// /observables of the run file (see observables_file.hpp).
#include "coupling/runs/observables_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/file_header.hpp"
#include "coupling/runs/run_paths.hpp"

namespace granflux {

namespace {
void write_value(H5File& f, const std::string& g, const MeasuredValue& v) {
  std::vector<double> val, err, blocks, conv;
  for (const auto& e : v.v) {
    val.push_back(e.value), err.push_back(e.error), blocks.push_back(e.blocks),
        conv.push_back(e.converged ? 1 : 0);
  }
  f.write(g + "/value", val, v.units, v.description);
  f.write(g + "/error", err, v.units, "one standard error, block averaging");
  f.write(g + "/blocks", blocks, "1", "blocks at the level the error was read from");
  f.write(g + "/converged", conv, "1", "1 where the blocking curve reached a plateau");
  f.attr(g, "units", v.units);
  f.attr(g, "description", v.description);
}
}  // namespace

std::vector<std::string> requested_profiles(const MeasureSpec& m) {
  std::vector<std::string> out;
  auto add = [&](const std::string& name) {
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  };
  for (const StripeObserverInfo& o : kStripeObservers) {
    if (!m.wants(o.id)) continue;
    std::istringstream in(o.profiles);
    for (std::string name; in >> name;) add(name);
    if (o.id == StripeObserver::CollisionalFlux && m.wants(StripeObserver::KineticFlux)) add("q_x");
  }
  return out;
}

void write_observables(H5File& f, const MeasuredProfiles& p, const MeasureSpec& spec,
                       const WarmupInfo& w) {
  const std::string g = run_paths::kObservables;
  std::vector<double> edges, centres;
  for (int k = 0; k <= p.grid.size(); ++k) edges.push_back(p.grid.edge(k));
  for (int k = 0; k < p.grid.size(); ++k) centres.push_back(p.grid.centre(k));
  f.write(g + "/stripes/edges", edges, "a");
  f.write(g + "/stripes/centres", centres, "a");
  f.write(g + "/stripes/accessible_fraction", p.accessible, "1",
          "fraction of the stripe that disk centres reach");
  f.attr(g, "stripes", static_cast<long>(p.grid.size()));
  f.attr(g, "stripe_width", p.grid.width());
  f.attr(g, "duration", p.duration);
  f.attr(g, "blocks", static_cast<long>(p.blocks));
  f.attr(g, "sample_intervals_per_block", static_cast<long>(p.fine_blocks_per_block));
  f.attr(g, "warmup_method", std::string(to_string(w.method)));
  f.attr(g, "warmup_duration", w.duration);
  f.attr(g, "unconverged_error_bars", static_cast<long>(p.unconverged));
  f.attr(g, "normalisation",
         "per stripe area dx*Ly and elapsed time; exact time averages over free flights; "
         "collisional parts "
         "spread along the segment between the centres (paper Eqs. 4-5); q_x = -kappa dT/dx - mu "
         "dn/dx sign "
         "convention (docs/design.md §1)");
  for (const auto& name : requested_profiles(spec))
    if (const MeasuredValue* v = p.profile(name)) write_value(f, g + "/" + name, *v);
  for (const auto& v : p.globals) write_value(f, g + "/global/" + v.name, v);
  if (!p.histograms.empty()) {
    f.write(g + "/histograms/edges", p.histogram_edges, "v0");
    for (const auto& v : p.histograms) write_value(f, g + "/histograms/" + v.name, v);
  }
  for (const auto& c : p.checks) {
    const std::string cg = g + "/checks/" + c.name;
    std::vector<double> r, e, z;
    for (const auto& x : c.residual) {
      r.push_back(x.value), e.push_back(x.error);
      z.push_back(x.error > 0 ? x.value / x.error : 0.0);
    }
    f.write(cg + "/residual", r);
    f.write(cg + "/error", e);
    f.write(cg + "/z", z, "1");
    if (!c.where.empty()) f.write(cg + "/x", c.where, "a");
    f.attr(cg, "description", c.description);
    f.attr(cg, "max_abs_z", c.max_abs_z);
    f.attr(cg, "chi2_per_dof", c.chi2_per_dof);
    f.attr(cg, "dof", static_cast<long>(c.dof));
    if (c.exact) f.attr(cg, "relative_residual", c.relative);
    f.attr(cg, "pass", static_cast<long>(c.pass ? 1 : 0));
  }
}

std::string measurement_table(const MeasuredProfiles& p, const WarmupInfo& w) {
  std::string out = fmt::format(
      "measurement: {} stripes of dx = {:.4g}, {:.6g} time units in {} blocks ({} sample intervals "
      "each); "
      "warm-up {:.6g} ({})\n",
      p.grid.size(), p.grid.width(), p.duration, p.blocks, p.fine_blocks_per_block, w.duration,
      to_string(w.method));
  auto row = [&](const char* label, const char* name) {
    if (const MeasuredValue* v = p.global(name))
      out += fmt::format("  {:<24} {:>12.6g} ± {:.2g}\n", label, v->v[0].value, v->v[0].error);
  };
  row("T0", "T0");
  row("pressure p_xx", "pressure");
  row("wall power left", "wall_power_left");
  row("wall power right", "wall_power_right");
  row("wall force left", "wall_force_left");
  row("wall force right", "wall_force_right");
  row("dissipation (per length)", "loss_rate");
  row("q_x, outer quarters", "q_outer");
  for (const auto& c : p.checks) {
    if (c.exact)
      out += fmt::format("  check {:<22} relative residual {:.2e}  {}\n", c.name, c.relative,
                         c.pass ? "PASS" : "FAIL");
    else
      out += fmt::format("  check {:<22} max|z| = {:5.2f}  chi2/dof = {:5.2f} ({} dof)  {}\n",
                         c.name, c.max_abs_z, c.chi2_per_dof, c.dof, c.pass ? "PASS" : "FAIL");
  }
  if (p.unconverged > 0)
    out += fmt::format(
        "  note: {} error bars found no plateau in the blocking analysis (run longer)\n",
        p.unconverged);
  return out;
}

}  // namespace granflux
