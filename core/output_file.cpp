// OutputGuard (see output_file.hpp).
#include "core/output_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>

#include "core/error.hpp"

namespace granflux {

namespace fs = std::filesystem;

OutputGuard::OutputGuard(const std::string& path, const std::vector<std::string>& inputs,
                         const std::string& option) {
  std::error_code ec;
  for (const auto& in : inputs)
    if (!in.empty() && fs::exists(path, ec) && fs::exists(in, ec) && fs::equivalent(path, in, ec))
      throw InputError(
          fmt::format("{} {}: the output would overwrite the input {} (choose another name)",
                      option, path, in));
  // A finished output is renamed into place, which would replace a link rather than write its
  // target, and two names of one file would take two locks: a link is refused.
  if (fs::is_symlink(path, ec))
    throw InputError(fmt::format("{} {}: is a symbolic link (to {}); give the file's own path",
                                 option, path, fs::read_symlink(path, ec).string()));
  if (fs::is_directory(path, ec))
    throw InputError(fmt::format("{} {}: is a directory (give a file name)", option, path));
  const fs::path dir =
      fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  if (!fs::is_directory(dir, ec) || access(dir.c_str(), W_OK) != 0)
    throw InputError(fmt::format("{} {}: the directory {} does not exist or is not writable",
                                 option, path, dir.string()));
  lock_path_ = path + ".lock";
  fd_ = open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError(
        fmt::format("{} {}: cannot create the lock file {}", option, path, lock_path_));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    close(fd_);
    fd_ = -1;
    throw InputError(fmt::format(
        "{} {}: another granflux process is writing this file (lock {} held); wait for it "
        "or choose another name",
        option, path, lock_path_));
  }
}

OutputGuard::~OutputGuard() {
  if (fd_ < 0) return;
  unlink(lock_path_.c_str());
  close(fd_);
}

}  // namespace granflux
