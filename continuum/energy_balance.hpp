// The steady 1D energy balance of docs/design.md §4 as a first-order BVP on xi = (x - x_L)/(x_R -
// x_L):
//   s' = -Lc q / (T kappa_eff),  q' = Lc zeta,  m' = Lc n,  P' = 0,   s = ln T,
// kappa_eff = kappa + mu (dn/dT)_P, n from p(n, T) = P; states scaled by T_ref, q_ref, lambda,
// P_ref. Wall conditions (§5): exact-flux q = +-eta v P/2, temperature, temperature-jump; m(0) = 0,
// m(1) = lambda, less the disks a knudsen-layer wall holds, layer/(2 sqrt2 chi(phi_wall)) per unit
// length at each wall.
#pragma once
#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "continuum/closure.hpp"
#include "continuum/solve_report.hpp"
#include "core/scene.hpp"

namespace granflux {

using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat4 = Eigen::Matrix<double, 4, 4>;
using Vec2 = Eigen::Matrix<double, 2, 1>;
using Mat24 = Eigen::Matrix<double, 2, 4>;

enum class PointStatus { Ok, KappaEffNonPositive, DensityDiverges, NonFinite };

class ArrayClosure;

class EnergyBalance {
 public:
  // Throws ComputeError when the scene has no steady state (named cause), InputError for periodic
  // walls.
  EnergyBalance(const Scene& scene, const Closure& closure);

  PointStatus rhs(const Vec4& y, Vec4& f, Mat4* J) const;
  // Announces the states rhs/fields will be asked for next (with the Jacobian's neighbours if
  // `jacobian`): a closure evaluated in batches (ArrayClosure) computes them in one go; any other
  // closure ignores it.
  void prefetch(const std::vector<Vec4>& ys, bool jacobian) const;
  bool batched() const {
    return array_ != nullptr;
  }  // the closure is evaluated in batches (ArrayClosure)
  PointStatus bc(bool right, const Vec4& y, Vec2& g, Mat24* J) const;
  LocalFields fields(double xi, const Vec4& y) const;
  double density(const Vec4& y) const;  // n(T, P) of a state, NaN if beyond the divergence of chi

  Vec4 scaled(const Vec4& phys) const;
  Vec4 physical(const Vec4& y) const;
  std::vector<Vec4> initial_guess(const std::vector<double>& xi) const;
  // Cubic Hermite interpolation of a guess (physical units) onto new nodes, returned scaled.
  std::vector<Vec4> from_guess(const Guess& g, const std::vector<double>& xi) const;
  Guess to_guess(const std::vector<double>& xi, const std::vector<Vec4>& y) const;

  double x_of(double xi) const { return x_left_ + xi * length_; }
  double length() const { return length_; }
  double P_ref() const { return P_ref_; }
  double lambda() const { return lambda_; }
  const Closure& closure() const { return closure_; }
  std::string describe(PointStatus st, double xi, const Vec4& y) const;

 private:
  struct WallCondition {
    enum Kind { Flux, Temperature, Jump } kind = Flux;
    double v_eta = 0.0;  // eta * v_drive
    double T_wall = 0.0, jump = 0.0;
    double layer =
        0.0;  // knudsen-layer: mean free paths of wall density held outside the continuum profile
  };
  // The mass condition g = m_hat - m_wall_hat, with the wall layer's disks (scaled by lambda) at
  // this wall.
  PointStatus mass_condition(bool right, const Vec4& y, double& g,
                             Eigen::Matrix<double, 1, 4>& D) const;
  template <class S>
  PointStatus local(const S& s, const S& Phat, S& T, S& n, Transport<S>& tr, S& keff) const;
  // An ArrayClosure's Jacobian: central differences of the local state in (ln T, P_hat).
  PointStatus differenced(const Vec4& y, double& keff, double& zeta, double& n, Vec2& dkeff,
                          Vec2& dzeta, Vec2& dn) const;

  const Closure& closure_;
  const ArrayClosure* array_;  // null for the built-in closures (exact derivatives by AutoDiff)
  WallCondition wall_[2];
  double x_left_, length_, lambda_;
  double T_ref_, P_ref_, q_ref_;
};

// Temperature scale of the BVP: the homogeneous balance of docs/design.md §4 with the scene's own
// closure (the printed estimate, diagnostics.hpp, uses Henderson chi and the paper's zeta instead).
double reference_temperature(const Scene& scene, const Closure& closure);

}  // namespace granflux
