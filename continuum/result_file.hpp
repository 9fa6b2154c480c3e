// Writes a continuum solution to HDF5 (DESIGN.md §7): scene verbatim, program version, closure and
// solver, profiles with units, diagnostics as attributes.
#pragma once
#include <string>

#include "continuum/diagnostics.hpp"
#include "core/h5file.hpp"

namespace granflux {

void write_solution(H5File& file, const std::string& group, const Scene& scene, const Closure& closure,
                    const SolveReport& rep, const Diagnostics& d);
void write_scene_and_program(H5File& file, const Scene& scene);

}  // namespace granflux
