// TableReader (see toml_table.hpp).
#include "core/toml_table.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace granflux {

namespace {
thread_local KeyLog* current_log = nullptr;
}
KeyLog::KeyLog() : outer_(current_log) { current_log = this; }
KeyLog::~KeyLog() { current_log = outer_; }
KeyLog* KeyLog::active() { return current_log; }

const char* key_type_name(const KeyValue& v) {
  static const char* names[] = {"boolean", "integer",         "real",
                                "string",  "list of strings", "list of integers"};
  return names[v.index()];
}

void KeyLog::record(const std::string& key, KeyValue value, KeyValue fallback, bool given) {
  for (auto& r : records_)
    if (r.key == key) {
      r.value = std::move(value);
      r.given = given;
      return;
    }
  records_.push_back({key, key_type_name(value), "", std::move(value), std::move(fallback), given});
}

void KeyLog::allow(const std::string& key, const std::string& allowed) {
  for (auto& r : records_)
    if (r.key == key && r.allowed.empty()) r.allowed = allowed;
}

std::string TableReader::describe(const toml::node& n) {
  std::ostringstream os;
  n.visit([&](const auto& x) { os << x; });
  return fmt::format("{} ({})", os.str(),
                     toml::impl::node_type_friendly_names[static_cast<int>(n.type())]);
}

void TableReader::fail(const std::string& k, const char* expected, const toml::node& n) const {
  throw InputError(
      fmt::format("{}: key '{}' must be {}, got {}", context_, key(k), expected, describe(n)));
}

double TableReader::real(const std::string& k, double def) {
  const toml::node* n = get(k);
  if (!n) return logged(k, def, def);
  if (auto v = n->value_exact<double>()) {
    if (!std::isfinite(*v))
      throw InputError(fmt::format("{}: key '{}' = {} must be finite", context_, key(k), *v));
    return logged(k, *v, def);
  }
  if (auto v = n->value_exact<int64_t>()) return logged(k, static_cast<double>(*v), def);
  fail(k, "a number", *n);
}

long TableReader::integer(const std::string& k, long def) {
  const toml::node* n = get(k);
  if (!n) return logged(k, def, def);
  if (auto v = n->value_exact<int64_t>()) return logged(k, static_cast<long>(*v), def);
  fail(k, "an integer", *n);
}

bool TableReader::boolean(const std::string& k, bool def) {
  const toml::node* n = get(k);
  if (!n) return logged(k, def, def);
  if (auto v = n->value_exact<bool>()) return logged(k, *v, def);
  fail(k, "true or false", *n);
}

std::string TableReader::string(const std::string& k, const std::string& def) {
  const toml::node* n = get(k);
  if (!n) return logged(k, def, def);
  if (auto v = n->value_exact<std::string>()) return logged(k, *v, def);
  fail(k, "a string", *n);
}

std::string TableReader::choice(const std::string& k, const std::string& def,
                                const std::vector<std::string>& allowed) {
  const std::string v = string(k, def);
  if (KeyLog* log = context_ == "scene" ? KeyLog::active() : nullptr)
    log->allow(key(k), fmt::format("{}", fmt::join(allowed, ", ")));
  for (const auto& a : allowed)
    if (v == a) return v;
  throw InputError(fmt::format("{}: key '{}' = \"{}\" is not allowed (allowed: {})", context_,
                               key(k), v, fmt::join(allowed, ", ")));
}

std::vector<std::string> TableReader::strings(const std::string& k) {
  const toml::node* n = get(k);
  std::vector<std::string> out;
  if (!n) return logged(k, out, out);
  if (auto v = n->value_exact<std::string>()) return logged(k, std::vector<std::string>{*v}, {});
  const toml::array* a = n->as_array();
  if (!a) fail(k, "a list of strings", *n);
  for (const auto& e : *a) {
    auto v = e.value_exact<std::string>();
    if (!v) fail(k, "a list of strings", e);
    out.push_back(*v);
  }
  return logged(k, out, {});
}

std::vector<long> TableReader::integers(const std::string& k) {
  const toml::node* n = get(k);
  std::vector<long> out;
  if (!n) return logged(k, out, out);
  const toml::array* a = n->as_array();
  if (!a) fail(k, "a list of integers", *n);
  for (const auto& e : *a) {
    auto v = e.value_exact<int64_t>();
    if (!v) fail(k, "a list of integers", e);
    out.push_back(static_cast<long>(*v));
  }
  return logged(k, out, {});
}

const toml::table* TableReader::table(const std::string& k) {
  const toml::node* n = get(k);
  if (!n) return nullptr;
  if (!n->is_table()) fail(k, "a table", *n);
  return n->as_table();
}

void TableReader::reject_unknown() const {
  if (!t_) return;
  for (const auto& [k, v] : *t_) {
    const std::string name(k.str());
    if (!seen_.count(name))
      throw InputError(fmt::format("{}: unknown key '{}' (allowed here: {})", context_, key(name),
                                   fmt::join(seen_, ", ")));
  }
}

}  // namespace granflux
