// Fuzzes the scene parser with --set overrides: the input is a scene text, optionally followed by a
// line "#--set" and one KEY=VALUE override per line. Any outcome but a scene or an InputError (a
// crash, another exception, a sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/scene.hpp"
#include "coupling/runs/run_setup.hpp"
#include "particles/measurement.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t marker = input.find("\n#--set\n");
  const std::string text = input.substr(0, marker);
  std::vector<std::string> sets;
  if (marker != std::string::npos) {
    std::istringstream in(input.substr(marker + 8));
    for (std::string line; std::getline(in, line);) sets.push_back(line);
  }
  try {
    const granflux::Scene s = granflux::parse_scene(text, "fuzz", sets);
    (void)s.echo();
    (void)granflux::dynamics_difference(s, s);
    if (s.N < 100000) (void)granflux::measurement_config(s);
  } catch (const granflux::InputError&) {
  }
  return 0;
}
