// Why a steady solve failed, as a value: the solver's decisions (stop a continuation early, do not
// try one at all) branch on it, and its name goes beside the message, which says the same in words.
#pragma once
#include <array>
#include <string>
#include <utility>

#include "core/choices.hpp"
#include "core/error.hpp"

namespace granflux {

enum class SolveCause {
  None,           // converged
  NoSteadyState,  // the scene has none (no drive, or nothing dissipates): no continuation can help
  ClosePacking,  // the closure's density reaches close packing: the physics of the path, not a step
  IllPosedFlux,  // kappa_eff <= 0 in the solution
  NonFinite,     // a field of the solution is not finite
  NotConverged,  // Newton, the mesh or the continuation did not reach the tolerance
};

template <>
struct ChoiceNames<SolveCause> {
  static constexpr std::array<std::pair<SolveCause, const char*>, 6> table{
      {{SolveCause::None, "none"},
       {SolveCause::NoSteadyState, "no steady state"},
       {SolveCause::ClosePacking, "close packing"},
       {SolveCause::IllPosedFlux, "ill-posed heat flux"},
       {SolveCause::NonFinite, "non-finite field"},
       {SolveCause::NotConverged, "not converged"}}};
};

// A ComputeError that carries its cause.
class SolveError : public ComputeError {
 public:
  SolveError(SolveCause cause, const std::string& message) : ComputeError(message), cause_(cause) {}
  SolveCause cause() const { return cause_; }

 private:
  SolveCause cause_;
};

// The cause and its message; an empty message means no failure.
struct SolveFailure {
  SolveCause cause = SolveCause::None;
  std::string message;
  bool failed() const { return !message.empty(); }
};

}  // namespace granflux
