// The learnt closure's model and its file layout (/learnt, see learnt_model.hpp).
#include "continuum/learnt_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/h5file.hpp"

namespace granflux {

double LearntModel::v_of(double alpha) const {
  if (!(alpha_hi > alpha_lo)) return 0.0;
  return std::clamp(2 * (alpha - alpha_lo) / (alpha_hi - alpha_lo) - 1, -1.0, 1.0);
}

std::vector<double> LearntModel::basis(const LearntFunction& f, double phi, double alpha) const {
  std::vector<double> out;
  if (f.size() == 0) return out;
  const double u = std::clamp(2 * (phi - phi_lo) / (phi_hi - phi_lo) - 1, -1.0, 1.0);
  std::vector<double> Pu, Pv, d;
  legendre<double>(u, f.degree_phi + 1, Pu, d);
  legendre<double>(v_of(alpha), f.degree_alpha + 1, Pv, d);
  for (int j = 0; j <= f.degree_alpha; ++j)
    for (int i = 0; i <= f.degree_phi; ++i) out.push_back(Pu[i] * Pv[j]);
  return out;
}

PhiCorrection LearntModel::at(const LearntFunction& f, double alpha) const {
  PhiCorrection out;
  out.lo = phi_lo, out.hi = phi_hi;
  if (f.size() == 0) return out;
  std::vector<double> Pv, d;
  legendre<double>(v_of(alpha), f.degree_alpha + 1, Pv, d);
  out.c.assign(f.degree_phi + 1, 0.0);
  for (int j = 0; j <= f.degree_alpha; ++j)
    for (int i = 0; i <= f.degree_phi; ++i) out.c[i] += f.c[j * (f.degree_phi + 1) + i] * Pv[j];
  return out;
}

double LearntModel::value(const LearntFunction& f, double phi, double alpha, double* error) const {
  const std::vector<double> b = basis(f, phi, alpha);
  double v = 0, var = 0;
  for (size_t i = 0; i < b.size(); ++i) {
    v += f.c[i] * b[i];
    for (size_t j = 0; j < b.size(); ++j) var += b[i] * f.covariance[i * b.size() + j] * b[j];
  }
  if (error) *error = std::sqrt(std::max(var, 0.0));
  return v;
}

bool LearntModel::learnt_from(const std::string& fingerprint) const {
  return std::find(run_fingerprints.begin(), run_fingerprints.end(), fingerprint) !=
         run_fingerprints.end();
}

void LearntModel::write(H5File& file, const std::string& g) const {
  file.group(g);
  file.attr(g, "base", base), file.attr(g, "chi", chi), file.attr(g, "mu_from", mu_from);
  file.attr(g, "phi_lo", phi_lo), file.attr(g, "phi_hi", phi_hi);
  file.attr(g, "alpha_lo", alpha_lo), file.attr(g, "alpha_hi", alpha_hi);
  file.attr(g, "basis",
            std::string("coefficient = base x (1 + sum_ij c_ij P_i(u) P_j(v)), Legendre P, u = 2 "
                        "(phi - phi_lo)/(phi_hi - phi_lo) - 1, v = 2 (alpha - alpha_lo)/(alpha_hi "
                        "- alpha_lo) - 1, clamped to [-1, 1]; c index j (degree_phi + 1) + i"));
  file.attr(g, "run_paths", run_paths), file.attr(g, "run_fingerprints", run_fingerprints);
  for (const LearntFunction* f : {&pstar, &zeta, &kappa, &mu}) {
    const std::string p = g + "/" + f->name;
    file.group(p);
    file.attr(p, "degree_phi", static_cast<long>(f->degree_phi));
    file.attr(p, "degree_alpha", static_cast<long>(f->degree_alpha));
    file.write(p + "/coefficients", f->c, "1", "c_ij of the correction");
    file.write_array(p + "/covariance", f->covariance, {f->size(), f->size()}, "1");
  }
  file.write_array(g + "/kappa_mu_covariance", kappa_mu_covariance, {kappa.size(), mu.size()}, "1");
}

namespace {
void require_file(bool ok, const std::string& path, const std::string& what) {
  if (!ok)
    throw InputError(
        fmt::format("{}: not a learnt closure's file (`granflux learn -o`): {}", path, what));
}
}  // namespace

LearntModel LearntModel::read(const std::string& path) {
  const H5File file(path, H5File::Mode::Read);
  const std::string g = "/learnt";
  require_file(file.exists(g), path, "no /learnt group");
  LearntModel m;
  m.base = file.read_attr_string(g, "base"), m.chi = file.read_attr_string(g, "chi");
  m.mu_from = file.read_attr_string(g, "mu_from");
  m.run_paths = file.read_attr_strings(g, "run_paths");
  m.run_fingerprints = file.read_attr_strings(g, "run_fingerprints");
  m.phi_lo = file.read_attr_double(g, "phi_lo"), m.phi_hi = file.read_attr_double(g, "phi_hi");
  m.alpha_lo = file.read_attr_double(g, "alpha_lo");
  m.alpha_hi = file.read_attr_double(g, "alpha_hi");
  require_file(std::isfinite(m.phi_lo) && std::isfinite(m.phi_hi) && 0 < m.phi_lo &&
                   m.phi_lo < m.phi_hi && m.phi_hi < 1,
               path, "/learnt phi_lo, phi_hi must satisfy 0 < phi_lo < phi_hi < 1");
  require_file(std::isfinite(m.alpha_lo) && std::isfinite(m.alpha_hi) && 0 < m.alpha_lo &&
                   m.alpha_lo <= m.alpha_hi && m.alpha_hi <= 1,
               path, "/learnt alpha_lo, alpha_hi must satisfy 0 < alpha_lo <= alpha_hi <= 1");
  for (LearntFunction* f : {&m.pstar, &m.zeta, &m.kappa, &m.mu}) {
    const std::string p = g + "/" + f->name;
    require_file(file.exists(p + "/coefficients"), path, "no " + p + "/coefficients");
    f->degree_phi = static_cast<int>(file.read_attr_double(p, "degree_phi"));
    f->degree_alpha = static_cast<int>(file.read_attr_double(p, "degree_alpha"));
    require_file(f->degree_phi >= -1 && f->degree_phi <= 12 && f->degree_alpha >= 0 &&
                     f->degree_alpha <= 12 && (m.alpha_hi > m.alpha_lo || f->degree_alpha == 0),
                 path, p + " degree_phi in [-1, 12], degree_alpha in [0, 12] (0 for one alpha)");
    f->c = file.read(p + "/coefficients");
    f->covariance = file.read_array(p + "/covariance");
    require_file(f->c.size() == f->size() && f->covariance.size() == f->size() * f->size(), path,
                 p + "/coefficients and covariance must match the degrees");
    for (double v : f->c) require_file(std::isfinite(v), path, p + "/coefficients not finite");
  }
  m.kappa_mu_covariance = file.read_array(g + "/kappa_mu_covariance");
  require_file(m.kappa_mu_covariance.size() == m.kappa.size() * m.mu.size(), path,
               g + "/kappa_mu_covariance must be kappa x mu coefficients");
  return m;
}

}  // namespace granflux
