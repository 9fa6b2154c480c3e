// /checkpoint of the run file (and of the periodic checkpoint file): the engine state, the
// measurement's blocks and control state, and how the warm-up ended: everything a resumed run
// needs.
#pragma once
#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/choices.hpp"
#include "core/h5file.hpp"
#include "core/scene.hpp"

namespace granflux {

enum class WarmupMethod { None, Given, DriftTest, Forced };
template <>
struct ChoiceNames<WarmupMethod> {
  static constexpr std::array<std::pair<WarmupMethod, const char*>, 4> table{
      {{WarmupMethod::None, ""},
       {WarmupMethod::Given, "given"},
       {WarmupMethod::DriftTest, "drift test"},
       {WarmupMethod::Forced, "not detected (forced at half the budget)"}}};
};

struct WarmupInfo {
  WarmupMethod method = WarmupMethod::None;
  double duration = 0;
};

// The measurement side of a checkpoint.
struct MeasureCheckpoint {
  bool measuring = false;
  double warmup_end = 0, last_kinetic_integral = 0, last_time = 0;
  WarmupMethod warmup_method = WarmupMethod::None;
  std::vector<double> drift_history, state;  // state: the measurement's blocks, when measuring
};

// The engine and measurement part of /checkpoint (run observers add theirs).
struct Checkpoint {
  std::vector<double> engine_state;
  bool has_measure = false;
  MeasureCheckpoint measure;
  double time = 0;
  long collisions = 0;
  long intervals = 0;  // sample intervals run so far (the schedule of checkpoints and targets)
};

void write_checkpoint(H5File& f, const Checkpoint& c);
// The dataset at `path`, refused (InputError naming origin) unless whole and finite: a poisoned
// checkpoint would run on as NaN.
std::vector<double> read_finite(const H5File& f, const std::string& path,
                                const std::string& origin);
// Throws InputError naming `origin` when the file holds no /checkpoint group.
Checkpoint read_checkpoint(const H5File& f, const std::string& origin);
// A checkpoint file of its own (the header, then body), written to path.tmp and renamed into place.
void write_checkpoint_file(const std::string& path, const Scene& scene,
                           const std::function<void(H5File&)>& body);

}  // namespace granflux
