// A closure given as functions on arrays, f(n[], T[]) -> values[] (Python callables, for instance):
// kappa, mu, zeta and the pressure p(n, T). The density n(T, P) solves p(n, T) = P by safeguarded
// Newton; (dn/dT)_P = -p_T / p_n and all derivatives come from central differences with step
// eps^(1/3). Evaluations are batched: the solver announces the states of a Newton sweep (prefetch),
// which are computed in a few array calls and then read one by one (state).
#pragma once
#include <functional>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "continuum/closure.hpp"

namespace granflux {

// Fills out[i] = f(n[i], T[i]); throws InputError (a broken function) or returns non-finite values
// (a point outside the function's domain).
using ArrayFunction = std::function<void(const std::vector<double>& n, const std::vector<double>& T,
                                         std::vector<double>& out)>;

struct ArrayClosureFunctions {
  std::string name = "python";
  ArrayFunction kappa, mu, zeta, pressure;
};

// A local state at (T, P): the density and what the energy balance needs there.
struct ArrayState {
  bool ok = false;  // false: no density below close packing, or non-finite values
  double n = 0, kappa = 0, mu = 0, zeta = 0, dn_dT = 0;
};

class ArrayClosure : public GenericClosure<ArrayClosure> {
 public:
  ArrayClosure(const ClosureParams& p, ArrayClosureFunctions f);
  std::string name() const override { return f_.name; }
  std::string status() const override;

  // Computes the states at (T[i], P[i]) in one batch and keeps them for state().
  void prefetch(const std::vector<double>& T, const std::vector<double>& P) const;
  ArrayState state(double T, double P) const;  // from the last batches, or computed alone
  double pressure(double n, double T) const;
  double density_limit() const;  // n at which the search for p(n, T) = P stops (close packing)

  template <class S>
  Transport<S> compute(const S& n, const S& T) const;

 private:
  void batch(const std::vector<double>& T, const std::vector<double>& P,
             std::vector<ArrayState>& out) const;
  std::vector<double> call(const ArrayFunction& f, const std::vector<double>& n,
                           const std::vector<double>& T) const;

  ArrayClosureFunctions f_;
  struct KeyHash {
    size_t operator()(const std::pair<double, double>& k) const;
  };
  mutable std::mutex mutex_;
  mutable std::unordered_map<std::pair<double, double>, ArrayState, KeyHash> cache_;
};

}  // namespace granflux
