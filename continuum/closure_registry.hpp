// Registry of closures by name (continuum/closures/list.def holds one registration line each).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "continuum/closure.hpp"

namespace granflux {

struct ClosureInfo {
  std::string name, status, description;
};

std::vector<ClosureInfo> registered_closures();

// Closures defined at run time (ArrayClosure from Python): found by name like the built-in ones,
// for as long as they stay registered. A name of a built-in closure is refused (InputError).
using ClosureMaker = std::function<std::unique_ptr<Closure>(const ClosureParams&)>;
void register_closure(const ClosureInfo& info, ClosureMaker make);
void unregister_closure(const std::string& name);
// Throws InputError naming the unknown closure and listing the registered ones.
std::unique_ptr<Closure> make_closure(const ClosureParams& p);
std::unique_ptr<Closure> make_closure(const Scene& scene);

// closure.name = "learnt:FILE" (or "learnt" with closure.file): the closure `granflux learn` wrote.
std::unique_ptr<Closure> make_learnt(const ClosureParams& p);
bool is_learnt(const std::string& closure_name);
// The largest alpha the scene's closure accepts: 1, or a learnt closure's alpha_hi (where the
// solver's continuation in alpha may start).
double largest_alpha(const ClosureSpec& spec);

#define GRANFLUX_CLOSURE(id)                                  \
  std::unique_ptr<Closure> make_##id(const ClosureParams& p); \
  ClosureInfo info_##id();
#include "continuum/closures/list.def"
#undef GRANFLUX_CLOSURE

}  // namespace granflux
