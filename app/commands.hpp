// Subcommands of the granflux program; each registers its options on a CLI11 app.
#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace granflux::app {

// Returns the action to run if the subcommand was selected.
std::function<int()> add_solve(CLI::App& app);
std::function<int()> add_closures(CLI::App& app);
std::function<int()> add_simulate(CLI::App& app);

}  // namespace granflux::app
