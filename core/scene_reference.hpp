// The scene-key reference: every key the parser reads (found by parsing scenes that reach each one
// with the key log on), with its type, default, allowed range and meaning. `granflux scene --keys`
// prints it and a test checks docs/scenes.md against it, so the reference cannot drift from the
// parser.
#pragma once
#include <string>
#include <vector>

#include "core/scene_keys.hpp"

namespace granflux {

std::vector<KeyRecord> scene_key_reference();

struct KeyDoc {
  std::string key, type, default_text, allowed, meaning;
};
// The reference with meanings; throws std::logic_error when a key has no meaning or a meaning no
// key.
std::vector<KeyDoc> scene_key_docs();
std::string format_key_value(const KeyValue& v);  // as TOML writes it
std::string scene_key_markdown();                 // the table of docs/scenes.md

}  // namespace granflux
