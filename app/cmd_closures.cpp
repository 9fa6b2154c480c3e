// `granflux closures`: the registered closures with their status labels.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "continuum/closure_registry.hpp"

namespace granflux::app {

std::function<int()> add_closures(CLI::App& app) {
  auto* cmd = app.add_subcommand("closures", "List the registered constitutive closures and their status labels");
  auto json = std::make_shared<bool>(false);
  auto against = std::make_shared<std::vector<std::string>>();
  auto layer = std::make_shared<double>(2.0);
  cmd->add_flag("--json", *json, "Print the list as JSON on stdout");
  cmd->add_option("--against", *against, "Rank the closures by their bulk chi^2/dof against these runs");
  cmd->add_option("--wall-layer", *layer, "With --against: diameters next to each wall left out (default 2)");
  return [cmd, json, against, layer]() -> int {
    if (!cmd->parsed()) return -1;
    if (!against->empty()) return rank_closures(*against, *layer, *json);
    auto list = registered_closures();
    if (*json) {
      nlohmann::json out = nlohmann::json::array();
      for (const auto& c : list) out.push_back({{"name", c.name}, {"status", c.status}, {"description", c.description}});
      fmt::print("{}\n", out.dump(2));
      return 0;
    }
    for (const auto& c : list) fmt::print("{:<16} [{}]\n    {}\n", c.name, c.status, c.description);
    return 0;
  };
}

}  // namespace granflux::app
