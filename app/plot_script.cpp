// Plot scripts found relative to the executable (see plot_script.hpp).
#include "app/plot_script.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"

extern char** environ;

namespace granflux::app {

bool program_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (size_t start = 0, end; start <= dirs.size(); start = end + 1) {
    end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::filesystem::path p = std::filesystem::path(dirs.substr(start, end - start)) / name;
    if (access(p.c_str(), X_OK) == 0) return true;
  }
  return false;
}

void run_plot_script(const std::string& script, const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path path = exe.parent_path().parent_path() / "share" / "granflux" / script;
  if (ec || !fs::exists(path))
    throw ComputeError(fmt::format("the plot script {} is not installed beside the program ({})",
                                   script, path.string()));
  // Debian's interpreter first: the scripts need its python3-matplotlib and python3-h5py. Its
  // argv[0] is its own path: Python finds its prefix from argv[0], and a bare "python3" would be
  // looked up in PATH, where an active pyenv, venv or conda puts another one with other packages.
  const bool debian = fs::exists("/usr/bin/python3");
  std::vector<std::string> argv_s = {debian ? "/usr/bin/python3" : "python3", path.string()};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  pid_t pid = 0;
  const int rc =
      debian ? posix_spawn(&pid, "/usr/bin/python3", &actions, nullptr, argv.data(), environ)
             : posix_spawnp(&pid, "python3", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    throw ComputeError(fmt::format("cannot start python3 for {}: {}", script, std::strerror(rc)));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw ComputeError(fmt::format("the plot script {} failed (exit {})", script,
                                   WIFEXITED(status) ? WEXITSTATUS(status) : -1));
}

}  // namespace granflux::app
