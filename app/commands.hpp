// Subcommands of the granflux program (listed in commands.def); each registers its options on a CLI11
// app and returns the action to run if it was selected (-1: not selected).
#pragma once
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <functional>
#include <string>

#include "core/result_record.hpp"

namespace granflux::app {

#define GRANFLUX_COMMAND(name) std::function<int()> add_##name(CLI::App& app);
#include "app/commands.def"
#undef GRANFLUX_COMMAND

// The default output name: the input's stem with a suffix, in the working directory.
std::string default_output(const std::string& input, const std::string& suffix);
inline void print_record(const ResultRecord& r, bool json) { fmt::print("{}", json ? r.json().dump(2) + "\n" : r.text()); }

}  // namespace granflux::app
