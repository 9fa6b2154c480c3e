// The local equation-of-state test (see local_eos.hpp).
#include "coupling/compare/local_eos.hpp"

#include <fmt/format.h>

#include <cmath>

#include "continuum/array_closure.hpp"
#include "continuum/closure_registry.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "coupling/compare/chi2_test.hpp"
#include "coupling/compare/compare.hpp"

namespace granflux {

LocalEosTest local_eos_test(const Scene& scene, const Observed& obs, double wall_layer, int draws) {
  if (obs.T.empty() || obs.n.empty() || obs.p.empty())
    throw InputError("the local EOS test needs the measured T, n and p_xx (observers n, T, p_xx)");
  const auto closure = make_closure(scene);
  const EquationOfState& eos = closure->eos();
  // A closure given as functions has its own pressure p(n, T): p* = p/(n T), derivatives by central
  // differences; the built-in ones p*(phi) of their equation of state.
  const auto* array = dynamic_cast<const ArrayClosure*>(closure.get());
  auto pstar = [&](double n, double T) {
    return array ? array->pressure(n, T) / (n * T) : eos.pstar(area_fraction(n));
  };
  LocalEosTest t;
  t.closure = closure->name(), t.eos_from = closure->eos_from();
  const std::vector<bool> bulk = bulk_stripes(obs.grid, scene.Lx, wall_layer);
  std::vector<int> used;
  for (int k = 0; k < obs.grid.size(); ++k)
    if (bulk[k] && obs.f[k] > 0 && obs.n[k] > 0 && obs.T[k] > 0 && obs.n_err[k] > 0 &&
        obs.T_err[k] > 0 && obs.p_err[k] > 0)
      used.push_back(k);
  const Eigen::Index K = static_cast<Eigen::Index>(used.size()), M = 3 * K;
  if (K == 0) return t;
  // Components (T_k, n_k, p_k) of the used stripes; the residual's gradient in them (delta method).
  Chi2Problem pr;
  pr.r.resize(K), pr.P = Eigen::MatrixXd::Zero(K, M), pr.sigma.resize(M), pr.direction.resize(K);
  const int G = obs.samples.groups;
  if (G > 0) pr.Y.resize(G, M);
  const size_t fields[3] = {0, 1, 4};  // T, n, p_xx in kStripeFields
  for (Eigen::Index i = 0; i < K; ++i) {
    const int k = used[i];
    const double T = obs.T[k], n = obs.n[k], p = obs.p[k], phi = area_fraction(n);
    const double ps = pstar(n, T), R = p / (n * T);
    // d p*/d n = (pi/4) d p*/d phi, with d(phi p*)/d phi = p* + phi p*'
    const double hn = 1e-5 * n, hT = 1e-5 * T;
    const double dps_dn = array ? (pstar(n + hn, T) - pstar(n - hn, T)) / (2 * hn)
                                : area_fraction(1.0) * (eos.dphi_pstar(phi) - ps) / phi;
    const double dps_dT = array ? (pstar(n, T + hT) - pstar(n, T - hT)) / (2 * hT) : 0.0;
    if (!std::isfinite(ps) || !std::isfinite(dps_dn) || !std::isfinite(dps_dT))
      throw InputError(fmt::format(
          "closure '{}': its pressure is not finite at n = {:.6g}, T = {:.6g} (stripe at x = "
          "{:.4g})",
          t.closure, n, T, obs.grid.centre(k)));
    pr.r(i) = R - ps;
    pr.P(i, 3 * i) = -R / T - dps_dT, pr.P(i, 3 * i + 1) = -R / n - dps_dn,
                pr.P(i, 3 * i + 2) = 1 / (n * T);
    pr.direction(i) = -(ps - 1);
    t.x.push_back(obs.grid.centre(k)), t.phi.push_back(phi), t.ratio.push_back(R),
        t.pstar.push_back(ps);
    for (int c = 0; c < 3; ++c) {
      pr.sigma(3 * i + c) = obs.field_err(fields[c])[k];
      for (int g = 0; g < G; ++g) pr.Y(g, 3 * i + c) = obs.samples.field[fields[c]][g][k];
    }
  }
  // Pseudo-values of the residuals themselves: their covariance is P S P' without shrinking the
  // strong within-stripe correlations of T, n and p_xx (which cancel in p/(n T)); shrinkage, when G
  // < K + 3, then acts between stripes only.
  if (G > 0)
    pr.Y = Eigen::MatrixXd(pr.Y * pr.P.transpose()), pr.P = Eigen::MatrixXd::Identity(K, K);
  t.test = chi2_test(pr, draws, 7);
  // The residual covariance, for the errors of p_xx/(n T) and the amplitude of p* - 1.
  const Eigen::MatrixXd C =
      G > 0 ? shrunk_mean_covariance(pr.Y)
            : Eigen::MatrixXd(pr.P * pr.sigma.cwiseAbs2().asDiagonal() * pr.P.transpose());
  for (Eigen::Index i = 0; i < K; ++i) t.residual_err.push_back(std::sqrt(C(i, i)));
  // On the range of C, as the chi^2 (a stripe without spread leaves a null direction).
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(C);
  const double top = es.eigenvalues().maxCoeff();
  const Eigen::VectorXd inv =
      es.eigenvalues().unaryExpr([top](double v) { return v > 1e-12 * top ? 1 / v : 0.0; });
  const Eigen::VectorXd d = -pr.direction, y = pr.r + d;  // y = R - 1
  const Eigen::VectorXd w =
      es.eigenvectors() * inv.asDiagonal() * (es.eigenvectors().transpose() * d);
  const double info = d.dot(w);
  if (top > 0 && info > 0 && std::isfinite(info))
    t.amplitude = w.dot(y) / info, t.amplitude_err = 1 / std::sqrt(info);
  return t;
}

void LocalEosTest::add_to(ResultRecord& rec) const {
  auto quiet = [&rec](const std::string& name, ResultValue v, const std::string& units,
                      const std::string& what) {
    rec.add("eos." + name, std::move(v), units, "local EOS test: " + what).in_h5 = false;
  };
  quiet("from", eos_from, "", "the closure whose p*(phi) is tested");
  quiet("points", static_cast<long>(x.size()), "", "bulk stripes scored");
  quiet("dof", static_cast<long>(test.dof), "", "degrees of freedom");
  quiet("chi2_dof", test.chi2_dof(), "1", "calibrated chi2/dof of p_xx/(n T) - p*(phi)");
  quiet("p_value", test.p_value, "1", "p-value");
  quiet("pstar_resolution", test.resolution, "1",
        "relative change of p* - 1 rejected at p = 0.01 with probability 1/2");
  quiet("amplitude", amplitude, "1",
        "measured collisional pressure over the closure's, (p/(nT) - 1)/(p* - 1)");
  quiet("amplitude_error", amplitude_err, "1", "its error");
  quiet("verdict", verdict(), "", "verdict");
}

}  // namespace granflux
