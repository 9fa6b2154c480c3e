// Typed, validated reading of one TOML table: every key read is remembered so that unknown keys can
// be rejected, and every rejection is one line naming the dotted key, the value and what is
// allowed.
#pragma once
#include <toml++/toml.h>

#include <set>
#include <string>
#include <vector>

#include "core/choices.hpp"
#include "core/scene_keys.hpp"

namespace granflux {

class TableReader {
 public:
  // `context` starts every message ("scene", "sweep"); `prefix` is the table's dotted name.
  TableReader(const toml::table* t, std::string prefix, std::string context = "scene")
      : t_(t), prefix_(std::move(prefix)), context_(std::move(context)) {}

  std::string key(const std::string& k) const { return prefix_.empty() ? k : prefix_ + "." + k; }
  bool has(const std::string& k) const { return t_ && t_->contains(k); }
  const toml::node* raw(const std::string& k) { return get(k); }

  double real(const std::string& k, double def);  // an integer is accepted for a real
  long integer(const std::string& k, long def);
  bool boolean(const std::string& k, bool def);
  std::string string(const std::string& k, const std::string& def);
  std::string choice(const std::string& k, const std::string& def,
                     const std::vector<std::string>& allowed);
  template <class E>
  E choice(const std::string& k, E def) {
    const std::string v = string(k, to_string(def));
    if (KeyLog* log = context_ == "scene" ? KeyLog::active() : nullptr)
      log->allow(key(k), fmt::format("{}", fmt::join(choice_names<E>(), ", ")));
    return parse_choice<E>(v, fmt::format("{}: key '{}'", context_, key(k)));
  }
  std::vector<std::string> strings(const std::string& k);  // a list of strings, or one string
  std::vector<long> integers(const std::string& k);
  const toml::table* table(const std::string& k);
  void reject_unknown() const;

  // "0.5 (floating-point)": a node as the messages show it.
  static std::string describe(const toml::node& n);

 private:
  const toml::node* get(const std::string& k) {
    seen_.insert(k);
    return t_ ? t_->get(k) : nullptr;
  }
  template <class T>
  T logged(const std::string& k, T v, const T& def) {
    if (KeyLog* log = context_ == "scene" ? KeyLog::active() : nullptr)
      log->record(key(k), v, def, has(k));
    return v;
  }
  [[noreturn]] void fail(const std::string& k, const char* expected, const toml::node& n) const;

  const toml::table* t_;
  std::string prefix_, context_;
  std::set<std::string> seen_;
};

}  // namespace granflux
