// `granflux scene [SCENE]`: a scene as the parser resolves it (TOML with the overrides applied, or
// every key with its value), and with --keys alone the reference of every scene key.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "core/scene_edit.hpp"
#include "core/scene_reference.hpp"

namespace granflux::app {

namespace {

struct SceneArgs {
  std::string scene;
  std::vector<std::string> sets;
  bool keys = false, markdown = false, json = false;
};

int run_scene(const SceneArgs& a) {
  if (a.scene.empty()) {
    if (!a.keys)
      throw InputError("scene: give a SCENE file, or --keys for the reference of every key");
    if (a.markdown) {
      fmt::print("{}", scene_key_markdown());
      return 0;
    }
    const std::vector<KeyDoc> docs = scene_key_docs();
    if (a.json) {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& d : docs)
        j.push_back({{"key", d.key},
                     {"type", d.type},
                     {"default", d.default_text},
                     {"allowed", d.allowed},
                     {"meaning", d.meaning}});
      fmt::print("{}\n", j.dump(2));
      return 0;
    }
    for (const auto& d : docs)
      fmt::print("{:<28} {:<16} {:<24} {}\n    {}\n", d.key, d.type, d.default_text, d.allowed,
                 d.meaning);
    return 0;
  }
  const Scene s = load_scene(a.scene, a.sets);
  if (!a.keys) {
    if (a.json)
      fmt::print("{}\n", nlohmann::json{{"scene", s.path}, {"toml", to_toml(s)}}.dump(2));
    else
      fmt::print("{}", to_toml(s));
    return 0;
  }
  nlohmann::json j = nlohmann::json::object();
  for (const auto& r : s.keys) {
    if (a.json)
      j[r.key] = format_key_value(r.value);
    else
      fmt::print("{:<28} = {:<24} {}\n", r.key, format_key_value(r.value),
                 r.given ? "" : "(default)");
  }
  if (a.json) fmt::print("{}\n", j.dump(2));
  return 0;
}

}  // namespace

std::function<int()> add_scene(CLI::App& app) {
  auto args = std::make_shared<SceneArgs>();
  auto* cmd = app.add_subcommand(
      "scene", "Show a scene as the parser resolves it, or the reference of every key");
  cmd->add_option("SCENE", args->scene,
                  "Scene file (TOML); omit with --keys for the key reference");
  cmd->add_option("--set", args->sets,
                  "Override a scene value, KEY=VALUE with a dotted key (repeatable)");
  cmd->add_flag("--keys", args->keys,
                "Every key with its value (with SCENE) or type, default, range, meaning");
  cmd->add_flag("--markdown", args->markdown,
                "With --keys alone: the reference as a Markdown table");
  cmd->add_flag("--json", args->json, "Machine-readable output");
  cmd->footer(
      "Examples:\n  granflux scene examples/fig2.toml --set system.alpha=0.8\n"
      "  granflux scene --keys");
  return [cmd, args]() -> int { return cmd->parsed() ? run_scene(*args) : -1; };
}

}  // namespace granflux::app
