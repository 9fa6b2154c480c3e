// granflux <subcommand> SCENE|RUN [options]: parse, call, report. Exit 0 ok, 1 no result, 2 bad input.
#include <fmt/format.h>

#include <cstdio>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "granflux/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"granflux: wall-driven granular gases -- particles, continuum, coupling"};
  app.set_version_flag("--version", std::string(granflux::kVersion));
  app.require_subcommand(1);
  std::vector<std::function<int()>> actions = {granflux::app::add_solve(app), granflux::app::add_closures(app),
                                                granflux::app::add_simulate(app),
                                                granflux::app::add_compare(app),    granflux::app::add_fit(app),
                                                granflux::app::add_optimise_bc(app), granflux::app::add_design(app),
                                                granflux::app::add_sweep(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    for (auto& a : actions)
      if (a) {
        int rc = a();
        if (rc >= 0) return rc;
      }
  } catch (const granflux::InputError& e) {
    fmt::print(stderr, "granflux: error: {}\n", e.what());
    return 2;
  } catch (const granflux::ComputeError& e) {
    fmt::print(stderr, "granflux: failed: {}\n", e.what());
    return 1;
  }
  return 0;
}
