// The plotting scripts installed with the program (share/granflux beside bin/), run by python3 with
// an argument vector: no user string ever reaches a shell.
#pragma once
#include <string>
#include <vector>

namespace granflux::app {

// Runs share/granflux/<script> with args; its stdout goes to stderr. Throws ComputeError on
// failure.
void run_plot_script(const std::string& script, const std::vector<std::string>& args);
bool program_on_path(const std::string& name);

}  // namespace granflux::app
