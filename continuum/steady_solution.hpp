// A solved steady profile that owns what it was solved with (scene, closure, energy balance), so
// that every field can be read at any x: T, n, phi, q, kappa, mu, zeta, p from the cubic Hermite
// interpolant of the solution (4th order, as the collocation), plus the integrals the coupling
// needs.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "continuum/diagnostics.hpp"
#include "continuum/steady_solver.hpp"
#include "core/result_record.hpp"

namespace granflux {

class Closure;
class H5File;
class EnergyBalance;

// Integrals over [a, b] of n, n T, q and zeta (dx), and the length b - a.
struct FieldIntegrals {
  double n = 0, nT = 0, q = 0, zeta = 0, length = 0;
};

class SteadySolution {
 public:
  // Solves `scene` with its own solver options (scene.solver), from `warm` if given. A scene
  // without a steady state gives converged() == false and the cause; only invalid input throws
  // (InputError).
  static SteadySolution solve(const Scene& scene, const Guess* warm = nullptr);
  SteadySolution(const Scene& scene, SolveReport report);

  bool converged() const { return report_.converged; }
  const std::string& cause() const { return report_.error; }
  const Scene& scene() const { return scene_; }
  const Closure& closure() const { return *closure_; }
  const SolveReport& report() const { return report_; }
  const Profiles& profiles() const { return report_.profiles; }  // on the solver's mesh
  const Guess& guess() const { return report_.guess; }           // for warm starts
  double pressure() const { return report_.pressure; }
  const Diagnostics& diagnostics() const { return diagnostics_; }

  // Fields at x in [x_L, x_R] (the centres' range; clamped). Throws ComputeError when not
  // converged.
  LocalFields at(double x) const;
  std::vector<LocalFields> at(const std::vector<double>& x) const;
  // 5-point Gauss-Legendre in pieces of at most 0.25 (clamped to the centres' range); throws
  // ComputeError when the profile is not admissible there.
  FieldIntegrals integrate(double a, double b) const;
  double mean_temperature() const;  // density-weighted over the whole interval

  // The numbers of `granflux solve` (its --json, its text summary, the HDF5 attributes).
  ResultRecord summary() const;
  // <group> with the summary as attributes and, if converged, <group>/profiles.
  void write(H5File& file, const std::string& group) const;
  // The file of `granflux solve -o`: /scene, /program and /continuum.
  void save(const std::string& path) const;

 private:
  const EnergyBalance& balance() const;
  Scene scene_;
  std::shared_ptr<const Closure> closure_;
  std::shared_ptr<const EnergyBalance> balance_;  // null when the scene has no steady state
  SolveReport report_;
  Diagnostics diagnostics_;
};

// A warm-started sequence of solves of `scene` with `key` (a dotted scene key) set to each value;
// each point starts from the last converged one. progress(i, count) after every point.
struct ParameterScan {
  Scene scene;  // the base scene
  std::string key;
  std::vector<double> values;
  std::vector<SteadySolution> points;
  double total_solver_seconds = 0;
  int failures = 0;
  // /scene, /program, /scan (key, total_solver_seconds) and /scan/point_NNNNN (scan_value) per
  // point.
  void save(const std::string& path) const;
};
// "KEY=START:STOP:COUNT" (COUNT in [1, 100000]) as the key and its COUNT evenly spaced values.
std::pair<std::string, std::vector<double>> parse_scan_spec(const std::string& spec);
ParameterScan scan_parameter(const Scene& scene, const std::string& key,
                             const std::vector<double>& values,
                             const std::function<void(size_t, size_t)>& progress = {});

}  // namespace granflux
