#pragma once
// RAII ownership of one CVODE instance (private to the automata library).
//
// The SUNDIALS context is owned by SundialsContext and must outlive every CvodeIntegrator made
// from it. Every handle is a unique_ptr with its SUNDIALS destructor; every return code is checked
// and turned into an exception naming the call. The C callbacks catch every exception, store it,
// return −1 to CVODE, and the exception is rethrown after CVode returns.

#include <exception>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "ode_integrator.hpp"
#include "sundials_callbacks.hpp"

namespace trady::detail {

/// Throws SolverError("<call> failed with code N (<CVODE's name for N>)") when flag < 0.
void check_cvode(int flag, const char* call);

/// One CVODE instance for a fixed state dimension.
class CvodeIntegrator final : public OdeIntegrator, private SundialsCallbacks {
 public:
  CvodeIntegrator(const SundialsContext& context, int dimension, const IntegratorSettings& settings);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  [[nodiscard]] int dimension() const override { return dimension_; }
  /// CVodeReInit (a multistep method restarts at order 1), then CVodeRootInit and
  /// CVodeSetRootDirection when the root set changed.
  void restart(double t0, ConstStateRef x0, RhsCallback rhs, RootCallback roots,
               const std::vector<int>& directions) override;
  /// One internal step (CV_ONE_STEP) not past stop_time.
  StepResult step(double stop_time, double& t_reached) override;
  [[nodiscard]] ConstStateRef state() const override;
  /// CVodeGetDky, k = 0.
  void interpolate(double t, StateRef y) const override;
  [[nodiscard]] std::vector<int> roots_found() const override;
  /// CVODE's counters since the last restart (CVodeReInit resets them).
  void accumulate_statistics(SolverStatistics& statistics) const override;

 private:
  struct NVectorDeleter {
    void operator()(N_Vector v) const { N_VDestroy(v); }
  };
  struct MatrixDeleter {
    void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
  };
  struct LinearSolverDeleter {
    void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
  };
  struct NonlinearSolverDeleter {
    void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
  };
  struct CvodeDeleter {
    void operator()(void* mem) const { CVodeFree(&mem); }
  };

  bool initialized_ = false;
  std::vector<int> directions_;  // the root directions CVODE was last given
  StateVector storage_;          // owned here, wrapped by N_VMake_Serial so SUNDIALS never frees it
  std::unique_ptr<std::remove_pointer_t<N_Vector>, NVectorDeleter> y_;
  StateVector dense_storage_;  // target of CVodeGetDky
  std::unique_ptr<std::remove_pointer_t<N_Vector>, NVectorDeleter> dense_;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> matrix_;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter> linear_solver_;
  std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinearSolverDeleter> nonlinear_solver_;
  std::unique_ptr<void, CvodeDeleter> memory_;
};

}  // namespace trady::detail
