// Subcommands of the granflux program; each registers its options on a CLI11 app and returns the
// action to run if it was selected (-1: not selected).
#pragma once
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <functional>
#include <string>

#include "core/result_record.hpp"

namespace granflux::app {

std::function<int()> add_solve(CLI::App& app);
std::function<int()> add_closures(CLI::App& app);
std::function<int()> add_simulate(CLI::App& app);
std::function<int()> add_compare(CLI::App& app);
std::function<int()> add_fit(CLI::App& app);
std::function<int()> add_optimise_bc(CLI::App& app);
std::function<int()> add_design(CLI::App& app);
std::function<int()> add_sweep(CLI::App& app);

// The default output name: the input's stem with a suffix, in the working directory.
std::string default_output(const std::string& input, const std::string& suffix);
inline void print_record(const ResultRecord& r, bool json) { fmt::print("{}", json ? r.json().dump(2) + "\n" : r.text()); }

}  // namespace granflux::app
