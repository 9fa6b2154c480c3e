// /observables of the run file: the measured profiles and globals with their error bars
// (docs/design.md §8), and their text table.
#pragma once
#include <string>
#include <vector>

#include "core/h5file.hpp"
#include "core/scene.hpp"
#include "coupling/runs/checkpoint.hpp"
#include "particles/profiles.hpp"

namespace granflux {

// Profile names written for the observers a scene lists.
std::vector<std::string> requested_profiles(const MeasureSpec& m);
void write_observables(H5File& f, const MeasuredProfiles& p, const MeasureSpec& spec,
                       const WarmupInfo& w);
// The measured values as a short text table (globals ± errors, the balance checks).
std::string measurement_table(const MeasuredProfiles& p, const WarmupInfo& w);

}  // namespace granflux
