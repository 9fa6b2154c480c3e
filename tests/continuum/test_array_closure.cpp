// A closure given as array functions (the path of Python closures) against the built-in closure it
// re-implements: its own density inversion and differenced Jacobian must reach the same profile.
#include <gtest/gtest.h>

#include <cmath>

#include "continuum/array_closure.hpp"
#include "continuum/closure_registry.hpp"
#include "continuum/steady_solution.hpp"
#include "core/error.hpp"

using namespace granflux;

namespace {
Scene fig2(const std::vector<std::string>& o = {}) {
  return parse_scene("[system]\nN = 256\nLx = 20.0\nLy = 25.0\nalpha = 0.9\n", "fig2", o);
}

// kappa, mu, zeta and p of the named built-in closure, as array functions; `calls` counts the
// batches.
ArrayClosureFunctions wrap(const ClosureParams& p, int* calls) {
  std::shared_ptr<const Closure> c = make_closure(p);
  auto field = [c, calls](int which) {
    return [c, calls, which](const std::vector<double>& n, const std::vector<double>& T,
                             std::vector<double>& out) {
      ++*calls;
      for (size_t i = 0; i < n.size(); ++i) {
        const auto t = c->transport(n[i], T[i]);
        const double v[4] = {t.kappa(), t.mu, t.zeta, c->eos().pressure(n[i], T[i])};
        out[i] = v[which];
      }
    };
  };
  ArrayClosureFunctions f;
  f.name = "array-jr";
  f.kappa = field(0);
  f.mu = field(1);
  f.zeta = field(2);
  f.pressure = field(3);
  return f;
}

struct Registered {
  int calls = 0;
  Registered() {
    register_closure({"array-jr", "test", "jenkins-richman as array functions"},
                     [this](const ClosureParams& p) {
                       ClosureParams base = p;
                       base.spec.name = "jenkins-richman";
                       return std::make_unique<ArrayClosure>(p, wrap(base, &calls));
                     });
  }
  ~Registered() { unregister_closure("array-jr"); }
};
}  // namespace

TEST(ArrayClosure, ReproducesTheBuiltInSolve) {
  Registered reg;
  for (const char* alpha : {"0.9", "0.7"}) {
    const SteadySolution a = SteadySolution::solve(fig2({fmt::format("system.alpha={}", alpha)}));
    const SteadySolution b = SteadySolution::solve(
        fig2({fmt::format("system.alpha={}", alpha), "closure.name=array-jr"}));
    ASSERT_TRUE(a.converged()) << a.cause();
    ASSERT_TRUE(b.converged()) << b.cause();
    // Both are solved to tol = 1e-8; the density inversion and the differenced Jacobian change only
    // the path.
    EXPECT_NEAR(b.pressure() / a.pressure(), 1.0, 1e-7) << alpha;
    for (double x : {-9.0, -4.0, 0.0, 3.0, 9.0}) {
      const LocalFields fa = a.at(x), fb = b.at(x);
      EXPECT_NEAR(fb.T / fa.T, 1.0, 1e-7) << x;
      EXPECT_NEAR(fb.n / fa.n, 1.0, 1e-7) << x;
      EXPECT_NEAR(fb.q, fa.q, 1e-7 * std::abs(a.profiles().q.front())) << x;
    }
  }
  // Batched: far fewer calls than the solver's point evaluations.
  EXPECT_LT(reg.calls, 3000);
}

TEST(ArrayClosure, BrokenFunctionsSayWhy) {
  ClosureParams p;
  p.alpha = 0.9;
  ArrayClosureFunctions f;
  EXPECT_THROW(ArrayClosure(p, f), InputError);
  int calls = 0;
  f = wrap(p, &calls);
  f.kappa = [](const std::vector<double>& n, const std::vector<double>&, std::vector<double>& out) {
    out.assign(n.size(), -1.0);  // kappa < 0: kappa_eff < 0 everywhere
  };
  register_closure({"negative", "test", ""},
                   [f](const ClosureParams& q) { return std::make_unique<ArrayClosure>(q, f); });
  const SteadySolution s =
      SteadySolution::solve(fig2({"closure.name=negative", "solver.continuation=false"}));
  EXPECT_FALSE(s.converged());
  EXPECT_NE(s.cause().find("kappa_eff"), std::string::npos) << s.cause();
  unregister_closure("negative");
  EXPECT_THROW(register_closure({"jenkins-richman", "", ""}, nullptr), InputError);
}
