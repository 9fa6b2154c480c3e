// Guarding an output path before a command runs: it must not be one of the command's inputs, its
// directory must be writable, and no other granflux process may be writing it (an advisory lock on
// <path>.lock, held while the guard lives).
#pragma once
#include <string>
#include <vector>

namespace granflux {

class OutputGuard {
 public:
  // option names the argument in messages ("-o"); InputError when the path cannot be used.
  OutputGuard(const std::string& path, const std::vector<std::string>& inputs,
              const std::string& option = "-o");
  ~OutputGuard();
  OutputGuard(const OutputGuard&) = delete;
  OutputGuard& operator=(const OutputGuard&) = delete;

 private:
  std::string lock_path_;
  int fd_ = -1;
};

}  // namespace granflux
