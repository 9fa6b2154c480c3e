// Closure lookup: the list comes from continuum/closures/list.def.
#include "continuum/closure_registry.hpp"

#include <fmt/format.h>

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
}  // namespace

std::vector<ClosureInfo> registered_closures() {
  std::vector<ClosureInfo> out;
  for (const auto& e : entries()) out.push_back(e.info());
  return out;
}

std::unique_ptr<Closure> make_closure(const ClosureParams& p) {
  std::vector<std::string> names;
  for (const auto& e : entries()) {
    ClosureInfo info = e.info();
    if (info.name == p.spec.name) return e.make(p);
    names.push_back(info.name);
  }
  throw InputError(fmt::format("scene: closure.name = \"{}\" is not a registered closure (allowed: {})", p.spec.name,
                               fmt::join(names, ", ")));
}

std::unique_ptr<Closure> make_closure(const Scene& scene) {
  ClosureParams p;
  p.alpha = scene.alpha;
  p.chi = chi_kind_from_name(scene.closure.chi);
  p.spec = scene.closure;
  return make_closure(p);
}

}  // namespace granflux
