// KINSOL Newton with line search on a banded system F(u) = 0 with a user Jacobian; shared by the
// collocation and the multiple-shooting solvers.
#pragma once
#include <sunmatrix/sunmatrix_band.h>

#include <functional>
#include <string>
#include <vector>

namespace granflux {

// Writes Jacobian entries straight into SUNDIALS band storage (KINSOL zeroes it before each call).
class BandWriter {
 public:
  explicit BandWriter(SUNMatrix J)
      : J_(J), upper_(SUNBandMatrix_UpperBandwidth(J)), lower_(SUNBandMatrix_LowerBandwidth(J)) {}
  void add(int i, int j, double v) {
    if (j - i > upper_ || i - j > lower_) {
      outside_ = outside_ || v != 0.0;
      return;
    }
    SM_ELEMENT_B(J_, i, j) += v;
  }
  bool outside() const { return outside_; }  // a non-zero entry fell outside the declared band

 private:
  SUNMatrix J_;
  sunindextype upper_, lower_;
  bool outside_ = false;
};

struct BandedSystem {
  int size = 0, upper = 0, lower = 0;
  // Residual: returns 0 on success, > 0 if the point is inadmissible (recoverable), < 0 fatal.
  std::function<int(const double* u, double* F)> residual;
  // Jacobian at the last residual point: adds every non-zero entry to the writer.
  std::function<int(const double* u, BandWriter& J)> jacobian;
};

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  double fnorm = 0.0;
  std::string flag;
  bool initial_point_inadmissible = false;  // the residual refused the starting point
};

NewtonResult solve_banded(const BandedSystem& sys, std::vector<double>& u, double ftol,
                          int max_iters);

}  // namespace granflux
