// The header every granflux HDF5 file starts with: /scene (the scene text verbatim with its --set
// overrides, and its path) and /program (name, version); and the scene read back from such a file.
#pragma once
#include <string>
#include <vector>

#include "core/h5file.hpp"
#include "core/scene.hpp"

namespace granflux {

namespace file_paths {
inline constexpr const char* kScene = "/scene";
inline constexpr const char* kProgram = "/program";
}  // namespace file_paths

void write_scene_and_program(H5File& file, const Scene& scene);
// /program alone (a file made from many scenes, such as a learnt closure's).
void write_program(H5File& file);

// The scene stored in `file` (its text re-parsed with the stored overrides, then `extra`), named
// origin in messages. Throws InputError when the file holds no /scene.
Scene read_scene(const H5File& file, const std::string& origin,
                 const std::vector<std::string>& extra = {});

}  // namespace granflux
