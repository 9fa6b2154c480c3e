// Closure helpers shared by all closures.
#include "continuum/closure.hpp"

#include <fmt/format.h>

namespace granflux {

bool Closure::dissipationless() const {
  const double n = number_density(0.2);
  return transport(n, 1.0).zeta == 0.0;
}

std::string Closure::describe_terms() const {
  const ClosureSpec& s = params_.spec;
  if (s.kappa_kinetic && s.kappa_collisional && s.mu && s.zeta) return "all terms";
  return fmt::format("kappa_kinetic={} kappa_collisional={} mu={} zeta={}", s.kappa_kinetic,
                     s.kappa_collisional, s.mu, s.zeta);
}

}  // namespace granflux
