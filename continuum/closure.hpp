// Constitutive closure: kappa(n,T) (kinetic + collisional parts), mu(n,T), zeta(n,T) and the
// equation of state, written once in a generic scalar type so that exact derivatives come from
// Eigen's AutoDiffScalar (docs/design.md §6). Heat flux convention: q = -kappa dT/dx - mu dn/dx.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <unsupported/Eigen/AutoDiff>

#include "continuum/equation_of_state.hpp"
#include "core/scene.hpp"

namespace granflux {

using AD = Eigen::AutoDiffScalar<Eigen::Vector2d>;

template <class S>
struct Transport {
  S kappa_kinetic, kappa_collisional, mu, zeta;
  S kappa() const { return kappa_kinetic + kappa_collisional; }
};

struct ClosureParams {
  double alpha = 1.0;
  ChiKind chi = ChiKind::Henderson;
  ClosureSpec spec;
};

class Closure {
 public:
  explicit Closure(const ClosureParams& p, double eos_alpha) : params_(p), eos_(eos_alpha, p.chi) {}
  virtual ~Closure() = default;

  virtual std::string name() const = 0;
  // What is verified, reconstructed or unverified; printed with every result.
  virtual std::string status() const = 0;

  // Coefficients with the scene's term switches applied.
  Transport<double> transport(double n, double T) const { return switched(raw(n, T)); }
  Transport<AD> transport(const AD& n, const AD& T) const { return switched(raw(n, T)); }

  const EquationOfState& eos() const { return eos_; }
  // The closure whose p*(phi) this one uses: its own name, or closure.eos's (a common equation of
  // state, so that closures are ranked by their transport alone).
  std::string eos_from() const { return eos_from_.empty() ? name() : eos_from_; }
  void use_eos_of(const Closure& other) { eos_ = other.eos_, eos_from_ = other.eos_from(); }
  const ClosureParams& params() const { return params_; }
  double alpha() const { return params_.alpha; }
  // True if the switches or the physics make zeta vanish identically (no dissipation).
  bool dissipationless() const;
  std::string describe_terms() const;

 protected:
  void correct_pstar(PhiCorrection f) { eos_.correct_pstar(std::move(f)); }
  virtual Transport<double> raw(double n, double T) const = 0;
  virtual Transport<AD> raw(const AD& n, const AD& T) const = 0;

 private:
  template <class S>
  Transport<S> switched(Transport<S> t) const {
    const ClosureSpec& s = params_.spec;
    if (!s.kappa_kinetic) t.kappa_kinetic = S(0.0);
    if (!s.kappa_collisional) t.kappa_collisional = S(0.0);
    if (!s.mu) t.mu = S(0.0);
    if (!s.zeta) t.zeta = S(0.0);
    if (s.kappa_scale != 1.0)
      t.kappa_kinetic *= s.kappa_scale, t.kappa_collisional *= s.kappa_scale;
    return t;
  }
  ClosureParams params_;
  EquationOfState eos_;
  std::string eos_from_;
};

// CRTP bridge: a closure implements `template <class S> Transport<S> compute(S n, S T) const` once.
template <class Derived>
class GenericClosure : public Closure {
 public:
  using Closure::Closure;

 protected:
  Transport<double> raw(double n, double T) const override {
    return static_cast<const Derived*>(this)->template compute<double>(n, T);
  }
  Transport<AD> raw(const AD& n, const AD& T) const override {
    return static_cast<const Derived*>(this)->template compute<AD>(n, T);
  }
};

}  // namespace granflux
