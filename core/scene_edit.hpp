// Typed scene edits: a scene changed by setting keys to typed values, validated by the parser's own
// reading of every key (same ranges, same one-line errors). The scene's fields are the truth: an
// edit writes the fields' TOML (to_toml), sets the edited keys in it and reads it back. `--set
// KEY=VALUE` and with_overrides are one front end of this API (docs/library.md, C++; docs/design.md
// §9).
#pragma once
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace granflux {

struct SceneEdit {
  std::string key;   // dotted, e.g. "system.alpha"
  KeyValue value;    // an integer is accepted where a real is read
  std::string text;  // the value as the user wrote it (--set); "" = written from `value`
};

// The scene with the edits applied together (later ones win), recorded among its overrides so that
// echo() and every result file show them. Throws InputError naming the key, the value and the
// range.
Scene edited(const Scene& scene, const std::vector<SceneEdit>& edits);
Scene edited(const Scene& scene, const std::string& key, KeyValue value);

// A scene file (or text) read with typed edits applied before validation, as --set applies its
// assignments: the file need not be valid without them.
Scene load_scene_with(const std::string& path, const std::vector<SceneEdit>& edits);
Scene parse_scene_with(const std::string& text, const std::string& origin,
                       const std::vector<SceneEdit>& edits);

// VALUE as TOML (numbers in the shortest form that reads back to the same value): the text an edit
// leaves among the overrides.
std::string toml_literal(const KeyValue& value);

// KEY=VALUE with VALUE in TOML syntax, or a bare string: the edits it makes (an inline table sets
// each of its keys). Throws InputError for a malformed assignment.
std::vector<SceneEdit> parse_assignment(const std::string& assignment);

// Every assignment's edits, in order.
std::vector<SceneEdit> parse_assignments(const std::vector<std::string>& assignments);

// The scene re-read with more --set assignments after its own (validated like --set).
Scene with_overrides(const Scene& scene, const std::vector<std::string>& extra);

// The scene as one TOML document written from its fields (the keys given, and any key whose value
// differs from its default); parse_scene reads it back to the same scene.
std::string to_toml(const Scene& scene);

}  // namespace granflux
