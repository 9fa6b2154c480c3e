// granflux <subcommand> SCENE|RUN [options]: parse, call, report. Exit codes: 0 done, 1 no result
// (the computation or a write failed, or memory ran out), 2 bad input, 3 internal error, 130
// stopped by a signal. Every failure is one line on stderr (and a JSON object on stdout with
// --json).
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <new>
#include <nlohmann/json.hpp>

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
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {  // one line, like every other error
    fmt::print(stderr, "granflux: error: {}\n", e.what());
    return 2;
  }
  bool json = false;
  for (int i = 1; i < argc; ++i) json = json || std::string(argv[i]) == "--json";
  auto fail = [&](int code, const char* kind, const std::string& what) {
    fmt::print(stderr, "granflux: {}: {}\n", kind, what);
    if (json) fmt::print("{}\n", nlohmann::json{{"error", what}, {"exit_code", code}}.dump(2));
    return code;
  };
  try {
    for (auto& a : actions)
      if (int rc = a(); rc >= 0) return rc;
  } catch (const granflux::InputError& e) {
    return fail(2, "error", e.what());
  } catch (const granflux::ComputeError& e) {
    return fail(1, "failed", e.what());
  } catch (const std::bad_alloc&) {
    return fail(1, "failed", "out of memory (a smaller scene, or more memory, is needed)");
  } catch (const std::exception& e) {
    return fail(3, "internal error", e.what());
  } catch (...) {
    return fail(3, "internal error", "unknown exception");
  }
  return 0;
}
