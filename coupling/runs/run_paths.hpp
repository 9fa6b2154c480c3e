// Where the run file of `granflux simulate` keeps what (HDF5 paths): /scene and /program
// (core/file_header.hpp), /simulation, /observables, /checkpoint and the H5MD snapshots.
#pragma once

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

}  // namespace granflux
