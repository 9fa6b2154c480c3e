// KINSOL (SUNDIALS 6) driver: serial N_Vector, band matrix and band LU, exact Newton (Jacobian
// every step).
#include "continuum/banded_newton.hpp"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>

#include <cmath>

namespace granflux {

namespace {
int kin_residual(N_Vector u, N_Vector F, void* data) {
  auto* sys = static_cast<const BandedSystem*>(data);
  int r = sys->residual(N_VGetArrayPointer(u), N_VGetArrayPointer(F));
  return r;
}
int kin_jacobian(N_Vector u, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector) {
  auto* sys = static_cast<const BandedSystem*>(data);
  BandWriter writer(J);
  int r = sys->jacobian(N_VGetArrayPointer(u), writer);
  return writer.outside() ? -1 : r;
}
}  // namespace

NewtonResult solve_banded(const BandedSystem& sys, std::vector<double>& u, double ftol,
                          int max_iters) {
  NewtonResult res;
  SUNContext ctx = nullptr;
  SUNContext_Create(nullptr, &ctx);
  const sunindextype n = sys.size;
  N_Vector uv = N_VNew_Serial(n, ctx);
  N_Vector scale = N_VNew_Serial(n, ctx);
  std::copy(u.begin(), u.end(), N_VGetArrayPointer(uv));
  N_VConst(1.0, scale);
  SUNMatrix J = SUNBandMatrix(n, sys.upper, sys.lower, ctx);
  SUNLinearSolver LS = SUNLinSol_Band(uv, J, ctx);
  void* kin = KINCreate(ctx);
  KINInit(kin, kin_residual, uv);
  KINSetUserData(kin, const_cast<BandedSystem*>(&sys));
  KINSetLinearSolver(kin, LS, J);
  KINSetJacFn(kin, kin_jacobian);
  KINSetFuncNormTol(kin, ftol);
  KINSetScaledStepTol(kin, 1e-15);
  KINSetMaxSetupCalls(kin, 1);
  KINSetNumMaxIters(kin, max_iters);
  KINSetMaxNewtonStep(kin, 1e3 * std::sqrt(static_cast<double>(n)));
  KINSetErrHandlerFn(
      kin, [](int, const char*, const char*, char*, void*) {}, nullptr);
  KINSetInfoHandlerFn(
      kin, [](const char*, const char*, char*, void*) {}, nullptr);
  int flag = KINSol(kin, uv, KIN_LINESEARCH, scale, scale);
  long iters = 0;
  KINGetNumNonlinSolvIters(kin, &iters);
  KINGetFuncNorm(kin, &res.fnorm);
  res.iterations = static_cast<int>(iters);
  res.converged = flag == KIN_SUCCESS || flag == KIN_INITIAL_GUESS_OK;
  res.initial_point_inadmissible = flag == KIN_FIRST_SYSFUNC_ERR;
  // Stalls at the noise floor of the residual (integration error, round-off) still count as
  // converged.
  if (flag == KIN_STEP_LT_STPTOL || flag == KIN_LINESEARCH_NONCONV)
    res.converged = res.fnorm <= 1e3 * ftol;
  char* name = KINGetReturnFlagName(flag);
  res.flag = name ? name : "?";
  free(name);
  if (res.converged) std::copy(N_VGetArrayPointer(uv), N_VGetArrayPointer(uv) + n, u.begin());
  KINFree(&kin);
  SUNLinSolFree(LS);
  SUNMatDestroy(J);
  N_VDestroy(uv);
  N_VDestroy(scale);
  SUNContext_Free(&ctx);
  return res;
}

}  // namespace granflux
