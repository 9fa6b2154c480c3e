// MeasuredBoundary (see measured_boundary.hpp).
#include "coupling/compare/measured_boundary.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"

namespace granflux {

namespace {
constexpr double kEdgeWeights[4] = {-1.0 / 12, 7.0 / 12, 7.0 / 12, -1.0 / 12};

// The first stripe edge at or inside x (inward: up for the left end, down for the right), with
// stripes j-2 .. j+1 around it inside the box and fully reachable.
int edge_inside(double x, const Observed& o, const char* key, bool left) {
  const StripeGrid& g = o.grid;
  const double u = (x - g.edge(0)) / g.width();
  const int j = static_cast<int>(left ? std::ceil(u - 1e-9) : std::floor(u + 1e-9));
  bool ok = j >= 2 && j + 1 < g.size();
  for (int k = j - 2; ok && k <= j + 1; ++k) ok = o.f[k] >= 1.0 - 1e-12;
  if (!ok)
    throw InputError(fmt::format(
        "boundary.{} = {}: the stripe edge inside it needs two fully reachable stripes on each "
        "side (stripes of width {:.4g} from {:.4g} to {:.4g})",
        key, x, g.width(), g.edge(0), g.edge(g.size())));
  return j;
}

// T at the edge j from n T and n reconstructed separately; its error from the T errors with the
// same weights; dT, dn: its derivatives by each stripe's T and n.
void edge_temperature(const Observed& o, int j, double& T, double& err, std::vector<double>& dT,
                      std::vector<double>& dn) {
  double nT = 0, n = 0, var = 0;
  for (int i = 0; i < 4; ++i) {
    const int k = j - 2 + i;
    nT += kEdgeWeights[i] * o.n[k] * o.T[k];
    n += kEdgeWeights[i] * o.n[k];
    var += kEdgeWeights[i] * kEdgeWeights[i] * o.T_err[k] * o.T_err[k];
  }
  T = nT / n;
  err = std::sqrt(var);
  dT.assign(o.T.size(), 0.0), dn.assign(o.n.size(), 0.0);
  for (int i = 0; i < 4; ++i) {
    const int k = j - 2 + i;
    dT[k] = kEdgeWeights[i] * o.n[k] / n;
    dn[k] = kEdgeWeights[i] * (o.T[k] - T) / n;
  }
}
// With the run's jackknife pseudo-values the three errors follow from the linear maps dT, dn
// applied to each group's T and n: the stripes' mutual correlations (neighbours share their slow
// fluctuations) count.
void jackknife_errors(const Observed& o, MeasuredBoundary& m) {
  const auto& yT = o.samples.field[0];
  const auto& yn = o.samples.field[1];
  const int G = o.samples.groups;
  if (static_cast<int>(yT.size()) != G || static_cast<int>(yn.size()) != G) return;
  double* err[3] = {&m.T_left_err, &m.T_right_err, &m.disks_err};
  for (int i = 0; i < 3; ++i) {
    std::vector<double> z(G, 0.0);
    double mean = 0;
    for (int g = 0; g < G; ++g) {
      for (size_t k = 0; k < o.T.size(); ++k) z[g] += m.dT[i][k] * yT[g][k] + m.dn[i][k] * yn[g][k];
      mean += z[g] / G;
    }
    double ss = 0;
    for (double v : z) ss += (v - mean) * (v - mean);
    *err[i] = std::sqrt(ss / ((G - 1.0) * G));
  }
}
}  // namespace

std::vector<SceneEdit> MeasuredBoundary::edits() const {
  return {{"boundary.family", std::string("measured"), ""},
          {"boundary.x_left", x_left, ""},
          {"boundary.x_right", x_right, ""},
          {"boundary.T_left", T_left, ""},
          {"boundary.T_right", T_right, ""},
          {"boundary.disks", disks, ""}};
}

std::vector<SceneEdit> MeasuredBoundary::edits_shifted(int which) const {
  MeasuredBoundary m = *this;
  if (which == 0) m.T_left += T_left_err;
  if (which == 1) m.T_right += T_right_err;
  if (which == 2) m.disks += disks_err;
  return m.edits();
}

MeasuredBoundary measured_boundary(const Scene& scene, const Observed& obs) {
  if (obs.T.empty() || obs.n.empty())
    throw InputError("boundary.family = measured needs the measured T and n (observers n, T)");
  MeasuredBoundary m;
  m.first = edge_inside(scene.bc.x_left, obs, "x_left", true);
  m.last = edge_inside(scene.bc.x_right, obs, "x_right", false);
  if (m.last - m.first < 2)
    throw InputError(fmt::format(
        "boundary.x_left = {}, x_right = {}: at least two stripes must lie between them",
        scene.bc.x_left, scene.bc.x_right));
  m.x_left = obs.grid.edge(m.first);
  m.x_right = obs.grid.edge(m.last);
  edge_temperature(obs, m.first, m.T_left, m.T_left_err, m.dT[0], m.dn[0]);
  edge_temperature(obs, m.last, m.T_right, m.T_right_err, m.dT[1], m.dn[1]);
  m.dT[2].assign(obs.T.size(), 0.0), m.dn[2].assign(obs.n.size(), 0.0);
  double var = 0;
  for (int k = m.first; k < m.last; ++k) {
    m.dn[2][k] = obs.grid.width() * scene.Ly;
    m.disks += obs.n[k] * obs.grid.width() * scene.Ly;
    var += std::pow(obs.n_err[k] * obs.grid.width() * scene.Ly, 2);
  }
  m.disks_err = std::sqrt(var);
  if (obs.samples.groups > 0) jackknife_errors(obs, m);
  return m;
}

}  // namespace granflux
