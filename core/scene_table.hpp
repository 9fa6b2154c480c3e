// The two halves of scene parsing that typed edits share with parse_scene (core-internal): setting a
// dotted key in a TOML table, and reading a whole table into a validated scene.
#pragma once
#include <toml++/toml.h>

#include <string>

#include "core/scene.hpp"

namespace granflux {

// Sets KEY (dotted) to `value` in `root`, creating the tables on its path. `what` starts the message
// when a part of the path is not a table ("--set 'a.b=1'").
void set_table_key(toml::table& root, const std::string& key, const KeyValue& value, const std::string& what);

// Reads every key of `root` into `s` (whose path, text and overrides are set), validates it and
// records the keys; throws InputError with one line naming key, value and allowed range.
void read_scene_table(const toml::table& root, Scene& s);

}  // namespace granflux
