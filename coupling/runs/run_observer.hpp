// What a run samples at its sample boundaries besides the profile measurement
// (particles/measurement): each run observer is made from the scene, or not at all when the scene
// does not ask for it (then it costs nothing), is checkpointed with the run and writes its part of
// the run file. A new one is one file in coupling/runs/observers/ defining make_<name>_observer,
// plus its line in run_observers.def.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/h5file.hpp"
#include "core/scene.hpp"

namespace granflux {

class Engine;

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual std::string name() const = 0;
  // At the start of a run that is not resumed, and after every sample interval.
  virtual void sample(const Engine& e) = 0;
  virtual void checkpoint(H5File& f) const = 0;  // its part of /checkpoint
  // Its part of a checkpoint written by checkpoint(); InputError naming origin when it does not
  // fit.
  virtual void restore(const H5File& f, const std::string& origin) = 0;
  virtual void write(H5File& f) const = 0;  // its part of the result file
};

// The observers the scene asks for, in the order of run_observers.def.
std::vector<std::unique_ptr<RunObserver>> make_run_observers(const Scene& scene, const Engine& e);

}  // namespace granflux
