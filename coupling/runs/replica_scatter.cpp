// The replica scatter check (see replica_scatter.hpp).
#include "coupling/runs/replica_scatter.hpp"

#include <gsl/gsl_cdf.h>

#include <cmath>
#include <string>

namespace granflux {

namespace {
const MeasuredValue* find(const std::vector<MeasuredValue>& values, const std::string& name) {
  for (const auto& v : values)
    if (v.name == name) return &v;
  return nullptr;
}
}  // namespace

BalanceCheck replica_scatter(const std::vector<MeasuredProfiles>& replicas) {
  BalanceCheck c;
  c.name = "replica_scatter";
  c.description =
      "replica values of every global and of n, T, q_x per stripe about their weighted mean; chi2 "
      "with replicas - 1 dof per value";
  if (replicas.size() < 2) {
    c.pass = true;
    return c;
  }
  double chi2 = 0;
  auto add = [&](const std::vector<const MeasuredValue*>& v) {
    for (size_t i = 0; i < v[0]->v.size(); ++i) {
      double sw = 0, swv = 0;
      bool usable = true;
      for (const MeasuredValue* r : v) {
        const BlockEstimate& e = r->v[i];
        if (!(e.error > 0) || !std::isfinite(e.value)) usable = false;
      }
      if (!usable) continue;
      for (const MeasuredValue* r : v) {
        const double w = 1.0 / (r->v[i].error * r->v[i].error);
        sw += w, swv += w * r->v[i].value;
      }
      const double mean = swv / sw;
      for (const MeasuredValue* r : v) {
        const BlockEstimate& e = r->v[i];
        const double d = e.value - mean, var = e.error * e.error - 1.0 / sw;
        chi2 += d * d / (e.error * e.error);
        BlockEstimate res;
        res.value = d, res.error = std::sqrt(std::max(var, 0.0)), res.blocks = e.blocks;
        c.residual.push_back(res);
        if (res.error > 0) c.max_abs_z = std::max(c.max_abs_z, std::abs(d) / res.error);
      }
      c.dof += static_cast<int>(v.size()) - 1;
    }
  };
  auto collect = [&](bool global, const std::string& name) {
    std::vector<const MeasuredValue*> v;
    for (const auto& r : replicas) {
      const MeasuredValue* m = find(global ? r.globals : r.profiles, name);
      if (!m || (!v.empty() && m->v.size() != v[0]->v.size())) return;
      v.push_back(m);
    }
    add(v);
  };
  for (const auto& g : replicas[0].globals) collect(true, g.name);
  for (const char* name : {"n", "T", "q_x"}) collect(false, name);
  c.chi2_per_dof = c.dof > 0 ? chi2 / c.dof : 0.0;
  const double p = c.dof > 0 ? gsl_cdf_chisq_Q(chi2, c.dof) : 1.0;
  c.pass = c.max_abs_z < 4.0 && p > 1e-3;
  return c;
}

}  // namespace granflux
