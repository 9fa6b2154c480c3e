// granflux <subcommand> SCENE|RUN [options]: parse, call, report. Exit 0 ok, 1 no result, 2 bad input.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "granflux/version.hpp"

std::string granflux::app::default_output(const std::string& input, const std::string& suffix) {
  return std::filesystem::path(input).stem().string() + suffix;
}

int main(int argc, char** argv) {
  using namespace granflux::app;
  CLI::App app{"granflux: wall-driven granular gases -- particles, continuum, coupling"};
  app.set_version_flag("--version", std::string(granflux::kVersion));
  app.require_subcommand(1);
  std::vector<std::function<int()>> actions;
#define GRANFLUX_COMMAND(name) actions.push_back(add_##name(app));
#include "app/commands.def"
#undef GRANFLUX_COMMAND
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    for (auto& a : actions)
      if (int rc = a(); rc >= 0) return rc;
  } catch (const granflux::InputError& e) {
    fmt::print(stderr, "granflux: error: {}\n", e.what());
    return 2;
  } catch (const granflux::ComputeError& e) {
    fmt::print(stderr, "granflux: failed: {}\n", e.what());
    return 1;
  }
  return 0;
}
