// /scene and /program (see file_header.hpp).
#include "core/file_header.hpp"

#include <fmt/format.h>

#include <sstream>

#include "core/error.hpp"
#include "granflux/version.hpp"

namespace granflux {

void write_scene_and_program(H5File& f, const Scene& scene) {
  f.group(file_paths::kScene);
  f.attr(file_paths::kScene, "text", scene.echo());
  f.attr(file_paths::kScene, "path", scene.path);
  write_program(f);
}

void write_program(H5File& f) {
  f.group(file_paths::kProgram);
  f.attr(file_paths::kProgram, "name", std::string("granflux"));
  f.attr(file_paths::kProgram, "version", std::string(kVersion));
}

Scene read_scene(const H5File& f, const std::string& origin,
                 const std::vector<std::string>& extra) {
  if (!f.exists(file_paths::kScene))
    throw InputError(fmt::format("{}: not a granflux result file (no /scene)", origin));
  const std::string echo = f.read_attr_string(file_paths::kScene, "text");
  // The echo is the verbatim text, then the overrides as "# KEY = VALUE" lines after the marker.
  const size_t at = echo.find(kOverrideMarker);
  std::vector<std::string> overrides;
  if (at != std::string::npos) {
    std::istringstream in(echo.substr(at + std::string(kOverrideMarker).size()));
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("# ", 0) != 0) continue;
      const size_t eq = line.find(" = ");
      if (eq == std::string::npos) continue;
      overrides.push_back(line.substr(2, eq - 2) + "=" + line.substr(eq + 3));
    }
  }
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return parse_scene(echo.substr(0, at), origin + ":/scene", overrides);
}

}  // namespace granflux
