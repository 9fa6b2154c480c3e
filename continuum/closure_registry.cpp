// Closure lookup: the list comes from continuum/closures/list.def.
#include "continuum/closure_registry.hpp"

#include <fmt/format.h>

#include <map>
#include <mutex>

#include "continuum/array_closure.hpp"
#include "core/error.hpp"

namespace granflux {

namespace {
struct Entry {
  ClosureInfo (*info)();
  std::unique_ptr<Closure> (*make)(const ClosureParams&);
};
const std::vector<Entry>& entries() {
  static const std::vector<Entry> list = {
#define GRANFLUX_CLOSURE(id) {&info_##id, &make_##id},
#include "continuum/closures/list.def"
#undef GRANFLUX_CLOSURE
  };
  return list;
}
struct RuntimeEntry {
  ClosureInfo info;
  ClosureMaker make;
};
std::mutex runtime_mutex;
std::map<std::string, RuntimeEntry>& runtime_entries() {
  static std::map<std::string, RuntimeEntry> map;
  return map;
}
}  // namespace

std::vector<ClosureInfo> registered_closures() {
  std::vector<ClosureInfo> out;
  for (const auto& e : entries()) out.push_back(e.info());
  std::lock_guard<std::mutex> lock(runtime_mutex);
  for (const auto& [name, e] : runtime_entries()) out.push_back(e.info);
  return out;
}

bool is_learnt(const std::string& name) {
  return name == "learnt" || name.rfind("learnt:", 0) == 0;
}

void register_closure(const ClosureInfo& info, ClosureMaker make) {
  if (is_learnt(info.name))
    throw InputError(fmt::format(
        "closure name \"{}\" is reserved for learnt closures (learnt:FILE); choose another",
        info.name));
  for (const auto& e : entries())
    if (e.info().name == info.name)
      throw InputError(fmt::format(
          "closure name \"{}\" is taken by a built-in closure (choose another)", info.name));
  std::lock_guard<std::mutex> lock(runtime_mutex);
  runtime_entries()[info.name] = {info, std::move(make)};
}

void unregister_closure(const std::string& name) {
  std::lock_guard<std::mutex> lock(runtime_mutex);
  runtime_entries().erase(name);
}

namespace {
std::unique_ptr<Closure> make_named(const ClosureParams& p, const char* key) {
  if (is_learnt(p.spec.name)) return make_learnt(p);
  std::vector<std::string> names;
  for (const auto& e : entries()) {
    ClosureInfo info = e.info();
    if (info.name == p.spec.name) return e.make(p);
    names.push_back(info.name);
  }
  ClosureMaker runtime;
  {
    std::lock_guard<std::mutex> lock(runtime_mutex);
    if (auto it = runtime_entries().find(p.spec.name); it != runtime_entries().end())
      runtime = it->second.make;
  }
  if (runtime) return runtime(p);
  throw InputError(
      fmt::format("scene: {} = \"{}\" is not a registered closure (allowed: {}, or learnt:FILE)",
                  key, p.spec.name, fmt::join(names, ", ")));
}
}  // namespace

std::unique_ptr<Closure> make_closure(const ClosureParams& p) {
  auto c = make_named(p, "closure.name");
  if (p.spec.eos.empty() || p.spec.eos == p.spec.name) return c;
  if (dynamic_cast<const ArrayClosure*>(c.get()))
    throw InputError(fmt::format(
        "scene: closure.eos = \"{}\": closure '{}' has its own pressure function (closure.eos "
        "applies to the built-in closures)",
        p.spec.eos, p.spec.name));
  if (p.spec.eos == "constant")
    throw InputError(
        "scene: closure.eos = \"constant\": the constant closure takes its EOS from closure.base "
        "(name "
        "that closure)");
  ClosureParams q = p;
  q.spec.name = p.spec.eos, q.spec.eos.clear();
  const auto source = make_named(q, "closure.eos");
  if (dynamic_cast<const ArrayClosure*>(source.get()))
    throw InputError(fmt::format(
        "scene: closure.eos = \"{}\": a closure given as functions has no p*(phi) to lend "
        "(name a built-in closure)",
        p.spec.eos));
  c->use_eos_of(*source);
  return c;
}

std::unique_ptr<Closure> make_closure(const Scene& scene) {
  ClosureParams p;
  p.alpha = scene.alpha;
  p.chi = scene.closure.chi;
  p.spec = scene.closure;
  return make_closure(p);
}

}  // namespace granflux
