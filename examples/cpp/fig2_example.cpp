// The paper's Fig. 2 scene through the public API: the continuum profile, then a short simulation.
// Usage: fig2_example SCENE.toml [COLLISIONS]
#include <cstdio>
#include <string>

#include "continuum/steady_solution.hpp"
#include "core/error.hpp"
#include "coupling/runs/simulation_run.hpp"

int main(int argc, char** argv) {
  using namespace granflux;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENE.toml [COLLISIONS]\n", argv[0]);
    return 2;
  }
  try {
    const std::string collisions = argc > 2 ? argv[2] : "200000";
    const Scene scene = load_scene(argv[1], {"simulation.collisions=" + collisions});

    const SteadySolution theory = SteadySolution::solve(scene);
    if (!theory.converged()) {
      std::fprintf(stderr, "no steady state: %s\n", theory.cause().c_str());
      return 1;
    }
    const LocalFields centre = theory.at(0.0), wall = theory.at(scene.x_left());
    std::printf("theory     P = %.6g  T(0) = %.6g  T(wall) = %.6g  n(0) = %.6g  T0 = %.6g\n",
                theory.pressure(), centre.T, wall.T, centre.n, theory.mean_temperature());

    SimulationRun run(scene);
    run.run();
    const SimulationResult r = run.result();
    std::printf("simulation %ld collisions  P = %.6g  T0 = %.6g  (%s)\n",
                static_cast<long>(r.summary.number("collisions")), r.summary.number("pressure"),
                r.summary.number("mean_kinetic_energy_per_particle"), r.stopped.c_str());
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
