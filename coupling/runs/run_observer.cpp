// The registry of run observers (see run_observer.hpp).
#include "coupling/runs/run_observer.hpp"

namespace granflux {

#define GRANFLUX_RUN_OBSERVER(name) \
  std::unique_ptr<RunObserver> make_##name##_observer(const Scene& scene, const Engine& e);
#include "coupling/runs/run_observers.def"
#undef GRANFLUX_RUN_OBSERVER

std::vector<std::unique_ptr<RunObserver>> make_run_observers(const Scene& scene, const Engine& e) {
  std::vector<std::unique_ptr<RunObserver>> out;
#define GRANFLUX_RUN_OBSERVER(name) \
  if (auto o = make_##name##_observer(scene, e)) out.push_back(std::move(o));
#include "coupling/runs/run_observers.def"
#undef GRANFLUX_RUN_OBSERVER
  return out;
}

}  // namespace granflux
