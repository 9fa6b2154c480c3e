// /simulation of the run file: the summary as attributes and the global diagnostics sampled at
// every sample boundary (time series).
#pragma once
#include <string>
#include <vector>

#include "core/h5file.hpp"
#include "core/result_record.hpp"

namespace granflux {

class Engine;

// Global diagnostics sampled at every sample boundary.
struct TimeSeries {
  std::vector<double> time, ke, collisions, wall_left, wall_right, loss, px, py;
  void sample(const Engine& e);
};

// The series under `group`; with_units: the units and descriptions of the result file.
void write_series(H5File& f, const std::string& group, const TimeSeries& s, bool with_units);
TimeSeries read_series(const H5File& f, const std::string& group);

// /simulation: the summary as attributes (and as one JSON string, "summary").
void write_simulation(H5File& f, const ResultRecord& summary);

}  // namespace granflux
