// Subcommands of the granflux program; each registers its options on a CLI11 app.
#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/scene.hpp"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace granflux::app {

struct SimulateArgs {
  std::string scene, output, resume;
  std::vector<std::string> sets;
  bool json = false, check = false, quiet = false;
};
// The library-like halves of `simulate` and `solve`, for sweeps: one scene into one file, quiet.
int simulate_scene(const granflux::Scene& scene, const std::string& out, const SimulateArgs& a,
                   nlohmann::json* summary);
int solve_scene(const granflux::Scene& scene, const std::string& out, nlohmann::json* summary);

// SIGINT/SIGTERM: the signal caught (0 if none); simulations stop at their next sample boundary.
std::atomic<int>& interrupt_signal();
void install_interrupt_handlers();

// Returns the action to run if the subcommand was selected.
std::function<int()> add_solve(CLI::App& app);
std::function<int()> add_closures(CLI::App& app);
std::function<int()> add_simulate(CLI::App& app);
std::function<int()> add_compare(CLI::App& app);
std::function<int()> add_fit(CLI::App& app);
std::function<int()> add_optimise_bc(CLI::App& app);
std::function<int()> add_design(CLI::App& app);
std::function<int()> add_sweep(CLI::App& app);
// `granflux closures --against RUN...`: closures ranked by bulk chi^2/dof, best first.
int rank_closures(const std::vector<std::string>& runs, double wall_layer, bool json);

}  // namespace granflux::app
