// `granflux design SCENE.toml --target T0=...|P=...`: the drive that gives a target
// (coupling/walls/drive_design.hpp).
#include <fmt/format.h>

#include "app/commands.hpp"
#include "coupling/walls/drive_design.hpp"

namespace granflux::app {

namespace {

struct DesignArgs {
  std::string scene, target;
  std::vector<std::string> sets;
  bool json = false;
};

int run_design(const DesignArgs& a) {
  const DriveDesign d = design_drive(load_scene(a.scene, a.sets), a.target);
  if (a.json) {
    print_record(d.record(), true);
  } else {
    fmt::print("v_drive = {:.9g} gives {} = {:.9g} (target {:.9g}); {} solves, {:.3f} s\n",
               d.v_drive, d.quantity, d.achieved, d.target, d.solves, d.seconds);
    fmt::print("  use: --set walls.left.v_drive={0:.9g} --set walls.right.v_drive={0:.9g}\n",
               d.v_drive);
  }
  return 0;
}

}  // namespace

std::function<int()> add_design(CLI::App& app) {
  auto args = std::make_shared<DesignArgs>();
  auto* cmd = app.add_subcommand("design",
                                 "Find the drive v_drive that gives a target T0 or P (continuum)");
  cmd->add_option("SCENE", args->scene, "Scene file (TOML)")->required();
  cmd->add_option("--target", args->target, "T0=VALUE or P=VALUE")->required();
  cmd->add_option("--set", args->sets, "Override a scene value, KEY=VALUE (repeatable)");
  cmd->add_flag("--json", args->json, "Print the result as JSON on stdout");
  cmd->footer("Example:\n  granflux design examples/fig2.toml --target T0=0.01");
  return [cmd, args]() -> int { return cmd->parsed() ? run_design(*args) : -1; };
}

}  // namespace granflux::app
