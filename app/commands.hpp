// Subcommands of the granflux program (listed in commands.def); each registers its options on a
// CLI11 app and returns the action to run if it was selected (-1: not selected).
#pragma once
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "core/result_record.hpp"

namespace granflux::app {

#define GRANFLUX_COMMAND(name) std::function<int()> add_##name(CLI::App& app);
#include "app/commands.def"
#undef GRANFLUX_COMMAND

// The default output name: the input's stem with a suffix, in the working directory.
std::string default_output(const std::string& input, const std::string& suffix);
// A p-value as printed in tables ("<1e-300" below the double range the tests resolve).
inline std::string p_text(double p) { return p < 1e-300 ? "<1e-300" : fmt::format("{:.2g}", p); }
// A fitted amplitude with its error, or "-" when it has none.
inline std::string amplitude_text(double a, double err) {
  return err > 0 ? fmt::format("{:.4f} ± {:.4f}", a, err) : std::string("-");
}
inline void print_record(const ResultRecord& r, bool json) {
  fmt::print("{}", json ? r.json().dump(2) + "\n" : r.text());
}

}  // namespace granflux::app
