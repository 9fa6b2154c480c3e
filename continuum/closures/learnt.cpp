// A closure learnt from runs (learnt_model.hpp): kappa (both parts), mu, zeta and p* of the base
// closure, each times 1 + f(phi) with f the learnt correction at the scene's alpha. Derivatives
// stay exact (AutoDiff through the Legendre series). Outside the learnt phi range each f levels off
// from its edge value (phi_correction.hpp; said in the status of every result); outside the alpha
// range it is refused.
#include <fmt/format.h>

#include "continuum/closure_registry.hpp"
#include "continuum/learnt_model.hpp"
#include "core/choices.hpp"
#include "core/error.hpp"

namespace granflux {
namespace {

std::string degrees(const LearntFunction& f) {
  return f.size() == 0 ? "none"
                       : fmt::format("degree {} in phi, {} in alpha", f.degree_phi, f.degree_alpha);
}

class LearntClosure : public GenericClosure<LearntClosure> {
 public:
  LearntClosure(const ClosureParams& p, std::string file, LearntModel m,
                std::unique_ptr<Closure> base)
      : GenericClosure(p, base->eos().alpha()),
        file_(std::move(file)),
        model_(std::move(m)),
        base_(std::move(base)),
        zeta_(model_.at(model_.zeta, p.alpha)),
        kappa_(model_.at(model_.kappa, p.alpha)),
        mu_(model_.at(model_.mu, p.alpha)) {
    correct_pstar(model_.at(model_.pstar, p.alpha));
  }
  std::string name() const override { return "learnt:" + file_; }
  std::string status() const override {
    return fmt::format(
        "learnt from {} runs: {} x (1 + correction): p* {}, zeta {}, kappa {}, mu {} (mu: {}); "
        "learnt on phi in [{:.4g}, {:.4g}], alpha in [{:.4g}, {:.4g}]; outside that phi range "
        "each correction levels off from its edge value over a width of 0.1 of the range; base: {}",
        model_.run_paths.size(), model_.base, degrees(model_.pstar), degrees(model_.zeta),
        degrees(model_.kappa), degrees(model_.mu), model_.mu_from, model_.phi_lo, model_.phi_hi,
        model_.alpha_lo, model_.alpha_hi, base_->status());
  }
  const LearntModel& model() const { return model_; }

  template <class S>
  Transport<S> compute(const S& n, const S& T) const {
    Transport<S> t = base_->transport(n, T);
    const S phi = area_fraction(1.0) * n;
    if (kappa_.active()) {
      const S k = 1.0 + kappa_.eval(phi);
      t.kappa_kinetic *= k, t.kappa_collisional *= k;
    }
    if (mu_.active()) t.mu *= 1.0 + mu_.eval(phi);
    if (zeta_.active()) t.zeta *= 1.0 + zeta_.eval(phi);
    return t;
  }

 private:
  std::string file_;
  LearntModel model_;
  std::unique_ptr<Closure> base_;
  PhiCorrection zeta_, kappa_, mu_;
};

}  // namespace

namespace {
std::string learnt_file(const ClosureSpec& spec) {
  const std::string file = spec.name.rfind("learnt:", 0) == 0 ? spec.name.substr(7) : spec.file;
  if (file.empty())
    throw InputError(
        "scene: closure.name = \"learnt\" needs closure.file, or name the file: "
        "\"learnt:FILE\"");
  return file;
}
}  // namespace

double largest_alpha(const ClosureSpec& spec) {
  return is_learnt(spec.name) ? LearntModel::read(learnt_file(spec)).alpha_hi : 1.0;
}

std::unique_ptr<Closure> make_learnt(const ClosureParams& p) {
  const std::string file = learnt_file(p.spec);
  LearntModel m = LearntModel::read(file);
  const double tol = 1e-9;
  if (p.alpha < m.alpha_lo - tol || p.alpha > m.alpha_hi + tol)
    throw InputError(fmt::format(
        "scene: system.alpha = {:g} is outside the range [{:g}, {:g}] closure 'learnt:{}' was "
        "learnt on (a learnt closure is not extrapolated in alpha)",
        p.alpha, m.alpha_lo, m.alpha_hi, file));
  if (std::string(to_string(p.chi)) != m.chi)
    throw InputError(fmt::format(
        "scene: closure.chi = \"{}\": closure 'learnt:{}' corrects {} with chi = \"{}\"",
        std::string(to_string(p.chi)), file, m.base, m.chi));
  if (m.base.rfind("learnt", 0) == 0 || m.base == "constant")
    throw InputError(
        fmt::format("{}: /learnt base = \"{}\" must be a built-in closure", file, m.base));
  ClosureParams bp = p;
  bp.spec = ClosureSpec{};
  bp.spec.name = m.base, bp.spec.chi = p.chi;
  auto base = make_closure(bp);
  auto c = std::make_unique<LearntClosure>(p, file, std::move(m), std::move(base));
  if (!c->eos().monotone())
    throw InputError(fmt::format(
        "closure 'learnt:{}': its p*(phi) at alpha = {:g} makes the pressure fall with density "
        "somewhere below close packing (learn with a smaller basis)",
        file, p.alpha));
  return c;
}

}  // namespace granflux
