// Constant kappa and mu (the paper's fit with constant coefficients); zeta and the equation of
// state come from the closure named by closure.base.
#include <fmt/format.h>

#include "continuum/closure_registry.hpp"
#include "core/error.hpp"

namespace granflux {
namespace {

class ConstantClosure : public GenericClosure<ConstantClosure> {
 public:
  explicit ConstantClosure(const ClosureParams& p, std::unique_ptr<Closure> base)
      : GenericClosure(p, base->eos().alpha()), base_(std::move(base)) {}
  std::string name() const override { return "constant"; }
  std::string status() const override {
    return fmt::format("kappa = {:g}, mu = {:g} given; zeta from {} ({})", params().spec.kappa,
                       params().spec.mu_value, base_->name(), base_->status());
  }

  template <class S>
  Transport<S> compute(const S& n, const S& T) const {
    Transport<S> t;
    t.kappa_kinetic = S(params().spec.kappa);
    t.kappa_collisional = S(0.0);
    t.mu = S(params().spec.mu_value);
    t.zeta = base_->transport(n, T).zeta;
    return t;
  }

 private:
  std::unique_ptr<Closure> base_;
};

}  // namespace

std::unique_ptr<Closure> make_constant(const ClosureParams& p) {
  if (p.spec.base == "constant")
    throw InputError(
        "scene: closure.base = \"constant\" is not allowed (name the closure that supplies zeta)");
  ClosureParams bp = p;
  bp.spec = ClosureSpec{};
  bp.spec.name = p.spec.base;
  bp.spec.chi = p.spec.chi;
  return std::make_unique<ConstantClosure>(p, make_closure(bp));
}
ClosureInfo info_constant() {
  return {
      "constant", "user-given kappa, mu",
      "Constant kappa (closure.kappa) and mu (closure.mu_value); zeta and EOS from closure.base"};
}

}  // namespace granflux
