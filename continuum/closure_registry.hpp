// Registry of closures by name (continuum/closures/list.def holds one registration line each).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "continuum/closure.hpp"

namespace granflux {

struct ClosureInfo {
  std::string name, status, description;
};

std::vector<ClosureInfo> registered_closures();
// Throws InputError naming the unknown closure and listing the registered ones.
std::unique_ptr<Closure> make_closure(const ClosureParams& p);
std::unique_ptr<Closure> make_closure(const Scene& scene);

#define GRANFLUX_CLOSURE(id)                                      \
  std::unique_ptr<Closure> make_##id(const ClosureParams& p); \
  ClosureInfo info_##id();
#include "continuum/closures/list.def"
#undef GRANFLUX_CLOSURE

}  // namespace granflux
