// A closure learnt from runs (`granflux learn`): each coefficient of a base closure times
// 1 + f(phi, alpha), f = sum_ij c_ij P_i(u) P_j(v), Legendre polynomials in u, v scaled to the
// (phi, alpha) ranges of the data (docs/design.md §6, learnt closures), with the coefficients'
// covariance, the ranges, and the runs it was learnt from.
#pragma once
#include <string>
#include <vector>

#include "continuum/phi_correction.hpp"

namespace granflux {

class H5File;

struct LearntFunction {
  std::string name;     // pstar | zeta | kappa | mu
  int degree_phi = -1;  // -1: no correction (the base's coefficient)
  int degree_alpha = 0;
  std::vector<double> c;           // index j (degree_phi + 1) + i for P_i(u) P_j(v)
  std::vector<double> covariance;  // row-major, c.size() squared
  size_t size() const { return degree_phi < 0 ? 0 : (degree_phi + 1) * (degree_alpha + 1); }
};

inline LearntFunction named(const char* name) {
  LearntFunction f;
  f.name = name;
  return f;
}

struct LearntModel {
  std::string base = "garzo-dufty";  // the closure corrected
  std::string chi = "henderson";     // its pair correlation
  double phi_lo = 0, phi_hi = 1, alpha_lo = 1, alpha_hi = 1;
  LearntFunction pstar = named("pstar"), zeta = named("zeta"), kappa = named("kappa"),
                 mu = named("mu");
  std::vector<double> kappa_mu_covariance;               // kappa.size() x mu.size(), row-major
  std::string mu_from;                                   // "learnt", or why mu is the base's
  std::vector<std::string> run_paths, run_fingerprints;  // the runs learnt from

  // The basis functions P_i(u) P_j(v) at (phi, alpha), u and v clamped to [-1, 1].
  std::vector<double> basis(const LearntFunction& f, double phi, double alpha) const;
  // f's correction at a fixed alpha as a series in phi alone (phi_correction.hpp).
  PhiCorrection at(const LearntFunction& f, double alpha) const;
  // f(phi, alpha) and its standard error from the coefficients' covariance.
  double value(const LearntFunction& f, double phi, double alpha, double* error = nullptr) const;
  double v_of(double alpha) const;
  bool learnt_from(const std::string& fingerprint) const;

  void write(H5File& file, const std::string& group = "/learnt") const;
  // InputError naming the file and the dataset when it is not a learnt closure's file.
  static LearntModel read(const std::string& path);
};

}  // namespace granflux
