// One-line, user-facing errors: what was wrong (key or argument), the value, what is allowed.
#pragma once
#include <stdexcept>
#include <string>

namespace granflux {

// Bad input: a scene key, a command-line argument, a file. Exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A computation that cannot produce a trustworthy result; the message names the cause.
class ComputeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace granflux
