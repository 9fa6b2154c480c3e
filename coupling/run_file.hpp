// The run file of `granflux simulate` (HDF5), written and read in one place: /scene and /program
// (core/file_header.hpp), /simulation (summary attributes, time series), /observables (measured
// profiles with error bars, design notes "Run file") and /checkpoint (everything a resumed run needs).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/h5file.hpp"
#include "core/result_record.hpp"
#include "core/scene_edit.hpp"
#include "coupling/stripe_samples.hpp"
#include "particles/engine.hpp"
#include "particles/measurement.hpp"
#include "particles/profiles.hpp"

namespace granflux {

namespace run_paths {
inline constexpr const char* kSimulation = "/simulation";
inline constexpr const char* kTimeseries = "/simulation/timeseries";
inline constexpr const char* kObservables = "/observables";
inline constexpr const char* kCheckpoint = "/checkpoint";
inline constexpr const char* kEngineState = "/checkpoint/engine_state";
inline constexpr const char* kCheckpointSeries = "/checkpoint/series";
inline constexpr const char* kMeasure = "/checkpoint/measure";
inline constexpr const char* kMeasureControl = "/checkpoint/measure/control";
inline constexpr const char* kMeasureState = "/checkpoint/measure/state";
inline constexpr const char* kDriftHistory = "/checkpoint/measure/drift_history";
inline constexpr const char* kCheckpointSnapshots = "/checkpoint/snapshots";
inline constexpr const char* kH5md = "/h5md";  // particle snapshots in the H5MD 1.1 layout
inline constexpr const char* kParticles = "/particles/all";
}  // namespace run_paths

// Global diagnostics sampled at every sample boundary.
struct TimeSeries {
  std::vector<double> time, ke, collisions, wall_left, wall_right, loss, px, py;
  void sample(const Engine& e);
};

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

// The series under `group`; with_units: the units and descriptions of the result file.
void write_series(H5File& f, const std::string& group, const TimeSeries& s, bool with_units);
TimeSeries read_series(const H5File& f, const std::string& group);

// The engine and measurement part of /checkpoint (run observers add theirs).
struct Checkpoint {
  std::vector<double> engine_state;
  bool has_measure = false;
  MeasureCheckpoint measure;
  double time = 0;
  long collisions = 0;
};

void write_checkpoint(H5File& f, const Checkpoint& c);
// Throws InputError naming `origin` when the file holds no /checkpoint group.
Checkpoint read_checkpoint(const H5File& f, const std::string& origin);
// A checkpoint file of its own (the header, then body), written to path.tmp and renamed into place.
void write_checkpoint_file(const std::string& path, const Scene& scene, const std::function<void(H5File&)>& body);

// /simulation: the summary as attributes (and as one JSON string, "summary").
void write_simulation(H5File& f, const ResultRecord& summary);
// Profile names written for the observers a scene lists.
std::vector<std::string> requested_profiles(const MeasureSpec& m);
void write_observables(H5File& f, const MeasuredProfiles& p, const MeasureSpec& spec, const WarmupInfo& w);
// The measured values as a short text table (globals ± errors, the balance checks).
std::string measurement_table(const MeasuredProfiles& p, const WarmupInfo& w);

// The snapshots of a run file (or of its simulation.snapshot_file): their times, the number of disks and
// the box, checked against the H5MD layout (InputError naming the path when it does not hold).
struct SnapshotSeries {
  std::string path;
  std::vector<double> time;
  size_t disks = 0;
  double Lx = 0, Ly = 0;
  std::string left_wall, right_wall;  // wall kinds of the run's scene
  size_t frame_at(double t) const;    // the snapshot nearest to time t
};
SnapshotSeries read_snapshots(const std::string& path);

// A measured run read back: the scene (verbatim text plus its --set overrides), the measurement
// rebuilt from the stored blocks, and the profiles analysed from them.
struct RunData {
  std::string path;
  Scene scene;
  std::shared_ptr<Measurement> measurement;
  MeasuredProfiles profiles;
};

// extra_overrides may only touch what does not change the simulated system (closure.*, solver.*,
// boundary.*); anything else is a mismatched scene and an InputError naming the key.
RunData load_run(const std::string& path, const std::vector<std::string>& extra_overrides = {});
// The run's scene with typed edits of closure.*, solver.* or boundary.* (the same rule as load_run).
Scene theory_scene(const RunData& run, const std::vector<SceneEdit>& edits);

// The measured profiles the coupling uses, per stripe, with their error bars (empty when not measured).
struct Observed {
  StripeGrid grid;
  std::vector<double> f;  // reachable fraction of each stripe
  std::vector<double> T, T_err, n, n_err, q, q_err, zeta, zeta_err, p, p_err;
  double T0 = 0, T0_err = 0, P = 0, P_err = 0;
  StripeSamples samples;  // jackknife pseudo-values for the covariance (none: the errors as independent)
  const std::vector<double>& field(size_t f) const;      // by index into kStripeFields
  const std::vector<double>& field_err(size_t f) const;
};
Observed observed_from(const MeasuredProfiles& p);
// With the jackknife pseudo-values over `groups` groups of the run's blocks (stripe_samples.hpp).
Observed observed_with_samples(const RunData& run, int groups = 0);
// Profiles of the run with blocks [b0, b1) left out (values only), for jackknife errors.
MeasuredProfiles profiles_without(const RunData& run, size_t b0, size_t b1);
// The run's stripes without group g of `groups` equal groups of its stored blocks (a jackknife sample).
Observed observed_without_group(const RunData& run, int g, int groups);

}  // namespace granflux
