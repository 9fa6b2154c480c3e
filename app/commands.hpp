// Subcommands of the granflux program; each registers its options on a CLI11 app.
#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace granflux::app {

// Returns the action to run if the subcommand was selected.
std::function<int()> add_solve(CLI::App& app);
std::function<int()> add_closures(CLI::App& app);
std::function<int()> add_simulate(CLI::App& app);
std::function<int()> add_compare(CLI::App& app);
std::function<int()> add_fit(CLI::App& app);
std::function<int()> add_optimise_bc(CLI::App& app);
std::function<int()> add_design(CLI::App& app);
// `granflux closures --against RUN...`: closures ranked by bulk chi^2/dof, best first.
int rank_closures(const std::vector<std::string>& runs, double wall_layer, bool json);

}  // namespace granflux::app
