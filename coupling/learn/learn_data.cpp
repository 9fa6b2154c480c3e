// One run's stripes for learning a closure (see learn_data.hpp).
#include "coupling/learn/learn_data.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "core/fingerprint.hpp"
#include "coupling/compare/compare.hpp"

namespace granflux {

std::string run_fingerprint(const Scene& scene) { return fingerprint(scene.echo()); }

LearnRun learn_run(const RunData& run, double wall_layer, int groups, double max_anisotropy) {
  return learn_run(run.scene, observed_with_samples(run, groups), wall_layer, run.path,
                   max_anisotropy);
}

LearnRun learn_run(const Scene& scene, const Observed& o, double wall_layer,
                   const std::string& path, double max_anisotropy) {
  if (o.T.empty() || o.n.empty() || o.q.empty() || o.zeta.empty() || o.p.empty())
    throw InputError(fmt::format(
        "{}: learning needs the measured T, n, q_x, zeta and p_xx (observers = \"paper\" and "
        "p_xx)",
        path));
  const int G = o.samples.groups;
  if (G < 8)
    throw InputError(fmt::format(
        "{}: learning needs the jackknife over at least 8 block groups (the run has too few "
        "blocks: give it more samples)",
        path));
  LearnRun r;
  r.path = path, r.scene = scene, r.fingerprint = run_fingerprint(scene);
  const std::vector<bool> bulk = bulk_stripes(o.grid, scene.Lx, wall_layer);
  const double full = 1 - 1e-9;
  const int K = o.grid.size();
  // Leave-one-out value of field f in stripe k: theta_(g) = (G theta - y_g)/(G - 1).
  auto loo = [&](size_t f, int g, int k) {
    return (G * o.field(f)[k] - o.samples.field[f][g][k]) / (G - 1);
  };
  auto state = [&](int k, int g) {
    auto v = [&](size_t f, int kk) { return g < 0 ? o.field(f)[kk] : loo(f, g, kk); };
    StripeState s;
    const double h = o.grid.centre(k + 1) - o.grid.centre(k - 1);
    s.x = o.grid.centre(k), s.T = v(0, k), s.n = v(1, k), s.q = v(2, k), s.zeta = v(3, k),
    s.p = v(4, k), s.dT = (v(0, k + 1) - v(0, k - 1)) / h, s.dn = (v(1, k + 1) - v(1, k - 1)) / h;
    return s;
  };
  auto local = [&](int k) {
    return o.anisotropy.empty() || std::abs(o.anisotropy[k]) <= max_anisotropy;
  };
  std::vector<int> used, local_used;
  for (int k = 1; k + 1 < K; ++k)
    if (bulk[k] && o.f[k - 1] >= full && o.f[k] >= full && o.f[k + 1] >= full && o.n[k] > 0 &&
        o.T[k] > 0 && o.T_err[k] > 0 && o.n_err[k] > 0 && o.q_err[k] > 0 && o.zeta_err[k] > 0 &&
        o.p_err[k] > 0) {
      used.push_back(k);
      if (local(k)) local_used.push_back(k);
    }
  if (used.size() < 3)
    throw InputError(
        fmt::format("{}: fewer than 3 bulk stripes at least {:g} from the walls (--wall-layer)",
                    path, wall_layer));
  if (local_used.size() < 3) {
    r.skipped = fmt::format("{} of {} bulk stripes with |T_xx/T_yy - 1| <= {:g}", local_used.size(),
                            used.size(), max_anisotropy);
    return r;
  }
  used = local_used;
  for (int k : used) r.mean.push_back(state(k, -1));
  r.loo.assign(G, {});
  for (int g = 0; g < G; ++g)
    for (int k : used) r.loo[g].push_back(state(k, g));
  return r;
}

}  // namespace granflux
