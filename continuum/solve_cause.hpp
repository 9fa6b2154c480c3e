// Why a steady solve failed, as a value: the solver's decisions (stop a continuation early, do not
// try one at all) branch on it; the message says the same in words.
#pragma once
#include <string>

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
