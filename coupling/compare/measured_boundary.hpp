// The measured boundary family's conditions taken from a run (docs/design.md §5): the inner points
// snapped to stripe edges, T there reconstructed from the four nearest stripe averages (4th order:
// the point value between stripes j-1 and j is (-a[j-2] + 7 a[j-1] + 7 a[j] - a[j+1])/12 for n T
// and n), and the disks between them counted exactly from the stripes in between.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/scene_edit.hpp"
#include "coupling/runs/run_data.hpp"

namespace granflux {

struct MeasuredBoundary {
  double x_left = 0, x_right = 0;  // stripe edges
  int first = 0, last = 0;         // the stripes [first, last) lie between them
  double T_left = 0, T_left_err = 0, T_right = 0, T_right_err = 0, disks = 0, disks_err = 0;
  // d(T_left, T_right, disks)/d(measured T_k) and /d(n_k), per stripe k: the linear map from the
  // stripes to the imposed values, for the covariance of the residuals they leave.
  std::array<std::vector<double>, 3> dT, dn;
  // boundary.family = measured with these values, as scene edits.
  std::vector<SceneEdit> edits() const;
  // The same with one imposed value moved by its error (which = 0, 1, 2: T_left, T_right, disks).
  std::vector<SceneEdit> edits_shifted(int which) const;
};

// From the scene's boundary.x_left/x_right (the stripe edges at or inside them, with two fully
// reachable stripes on each side). Errors: from the jackknife pseudo-values through dT, dn when obs
// has them, else the stripes' errors combined as independent. Throws InputError when the points do
// not fit.
MeasuredBoundary measured_boundary(const Scene& scene, const Observed& obs);

}  // namespace granflux
