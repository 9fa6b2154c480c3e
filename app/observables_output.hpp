// The measured profiles in HDF5 (/observables, DESIGN.md §7) and as a short table on stdout.
#pragma once
#include <string>
#include <vector>

#include "core/h5file.hpp"
#include "core/scene.hpp"
#include "particles/profiles.hpp"

namespace granflux::app {

struct WarmupInfo {
  std::string method;  // "given", "drift test", "not detected (forced at half the budget)"
  double duration = 0;
};

// Profile names written for the observers a scene lists.
std::vector<std::string> requested_profiles(const MeasureSpec& m);
void write_observables(H5File& f, const MeasuredProfiles& p, const MeasureSpec& spec, const WarmupInfo& w);
void print_measurement_table(const MeasuredProfiles& p, const WarmupInfo& w);

}  // namespace granflux::app
