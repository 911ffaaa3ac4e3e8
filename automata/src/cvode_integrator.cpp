#include "cvode_integrator.hpp"

#include <cvode/cvode_ls.h>

#include <stdexcept>

namespace trady::detail {

void check_cvode(int flag, const char* call) {
  if (flag >= 0) return;
  const std::string text = std::string(call) + " failed with code " + std::to_string(flag) + " (" +
                           take_flag_name(CVodeGetReturnFlagName(flag)) + ")";
  throw SolverError(text);
}

SundialsContext::SundialsContext() {
  if (SUNContext_Create(nullptr, &context_) != 0 || context_ == nullptr) {
    throw std::runtime_error("SUNContext_Create failed");
  }
}

SundialsContext::~SundialsContext() { SUNContext_Free(&context_); }

CvodeIntegrator::CvodeIntegrator(const SundialsContext& context, int dimension, const IntegratorSettings& settings)
    : SundialsCallbacks(dimension),
      storage_(StateVector::Zero(dimension)),
      dense_storage_(StateVector::Zero(dimension)) {
  if (dimension <= 0) throw std::invalid_argument("CvodeIntegrator: dimension must be positive");
  SUNContext ctx = context.get();
  y_.reset(N_VMake_Serial(dimension, storage_.data(), ctx));
  dense_.reset(N_VMake_Serial(dimension, dense_storage_.data(), ctx));
  if (!y_ || !dense_) throw std::runtime_error("N_VMake_Serial failed");
  memory_.reset(CVodeCreate(settings.method == Integrator::kBdf ? CV_BDF : CV_ADAMS, ctx));
  if (!memory_) throw std::runtime_error("CVodeCreate failed");
  check_cvode(
      CVodeSetErrHandlerFn(memory_.get(), &CvodeIntegrator::error_handler, static_cast<SundialsCallbacks*>(this)),
      "CVodeSetErrHandlerFn");
  check_cvode(CVodeInit(memory_.get(), &CvodeIntegrator::rhs_trampoline, 0.0, y_.get()), "CVodeInit");
  check_cvode(CVodeSetUserData(memory_.get(), static_cast<SundialsCallbacks*>(this)), "CVodeSetUserData");
  check_cvode(CVodeSStolerances(memory_.get(), settings.relative_tolerance, settings.absolute_tolerance),
              "CVodeSStolerances");
  if (settings.method == Integrator::kAdamsFixedPoint) {
    // Fixed-point (functional) iteration: no Jacobian, no linear solver.
    nonlinear_solver_.reset(SUNNonlinSol_FixedPoint(y_.get(), 0, ctx));
    if (!nonlinear_solver_) throw std::runtime_error("SUNNonlinSol_FixedPoint failed");
    check_cvode(CVodeSetNonlinearSolver(memory_.get(), nonlinear_solver_.get()), "CVodeSetNonlinearSolver");
  } else {
    // Dense direct linear solver for the Newton iteration (BDF and Adams alike).
    matrix_.reset(SUNDenseMatrix(dimension, dimension, ctx));
    if (!matrix_) throw std::runtime_error("SUNDenseMatrix failed");
    linear_solver_.reset(SUNLinSol_Dense(y_.get(), matrix_.get(), ctx));
    if (!linear_solver_) throw std::runtime_error("SUNLinSol_Dense failed");
    check_cvode(CVodeSetLinearSolver(memory_.get(), linear_solver_.get(), matrix_.get()), "CVodeSetLinearSolver");
  }
  if (settings.max_step_s > 0.0) check_cvode(CVodeSetMaxStep(memory_.get(), settings.max_step_s), "CVodeSetMaxStep");
  check_cvode(CVodeSetNoInactiveRootWarn(memory_.get()), "CVodeSetNoInactiveRootWarn");
}

CvodeIntegrator::~CvodeIntegrator() {
  // Order matters: CVODE memory first, then the solver, the matrix and the vector it references.
  memory_.reset();
  nonlinear_solver_.reset();
  linear_solver_.reset();
  matrix_.reset();
  y_.reset();
  dense_.reset();
}

void CvodeIntegrator::restart(double t0, ConstStateRef x0, RhsCallback rhs, RootCallback roots,
                              const std::vector<int>& directions) {
  if (x0.size() != dimension_) {
    throw std::invalid_argument("CvodeIntegrator::restart: state has " + std::to_string(x0.size()) +
                                " components, solver has " + std::to_string(dimension_));
  }
  rhs_ = std::move(rhs);
  roots_ = std::move(roots);
  storage_ = x0;
  check_cvode(CVodeReInit(memory_.get(), t0, y_.get()), initialized_ ? "CVodeReInit" : "CVodeReInit (first start)");
  const bool first = !initialized_;
  initialized_ = true;
  // CVodeReInit keeps the root functions' count and directions; set them only when they change.
  if (first || directions != directions_) {
    root_count_ = static_cast<int>(directions.size());
    check_cvode(
        CVodeRootInit(memory_.get(), root_count_, root_count_ > 0 ? &CvodeIntegrator::root_trampoline : nullptr),
        "CVodeRootInit");
    directions_ = directions;
    if (root_count_ > 0) {
      std::vector<int> dirs = directions;
      check_cvode(CVodeSetRootDirection(memory_.get(), dirs.data()), "CVodeSetRootDirection");
    }
  }
}

StepResult CvodeIntegrator::step(double stop_time, double& t_reached) {
  check_cvode(CVodeSetStopTime(memory_.get(), stop_time), "CVodeSetStopTime");
  clear_pending();
  const int flag = CVode(memory_.get(), stop_time, y_.get(), &t_reached, CV_ONE_STEP);
  rethrow_pending();
  if (flag < 0) throw SolverError(failure("CVode", flag, take_flag_name(CVodeGetReturnFlagName(flag))));
  return flag == CV_ROOT_RETURN    ? StepResult::kRoot
         : flag == CV_TSTOP_RETURN ? StepResult::kStopTime
                                   : StepResult::kStep;
}

ConstStateRef CvodeIntegrator::state() const { return storage_; }

void CvodeIntegrator::interpolate(double t, StateRef y) const {
  check_cvode(CVodeGetDky(memory_.get(), t, 0, dense_.get()), "CVodeGetDky");
  y = dense_storage_;
}

std::vector<int> CvodeIntegrator::roots_found() const {
  std::vector<int> found(static_cast<std::size_t>(root_count_), 0);
  if (root_count_ > 0) check_cvode(CVodeGetRootInfo(memory_.get(), found.data()), "CVodeGetRootInfo");
  return found;
}

void CvodeIntegrator::accumulate_statistics(SolverStatistics& s) const {
  if (!initialized_) return;
  long value = 0;
  void* mem = memory_.get();
  if (CVodeGetNumSteps(mem, &value) >= 0) s.steps += value;
  if (CVodeGetNumRhsEvals(mem, &value) >= 0) s.rhs_evaluations += value;
  if (CVodeGetNumGEvals(mem, &value) >= 0) s.root_evaluations += value;
  if (CVodeGetNumJacEvals(mem, &value) >= 0) s.jacobian_evaluations += value;
  if (CVodeGetNumErrTestFails(mem, &value) >= 0) s.error_test_failures += value;
  if (CVodeGetNumNonlinSolvIters(mem, &value) >= 0) s.nonlinear_iterations += value;
  if (CVodeGetNumNonlinSolvConvFails(mem, &value) >= 0) s.nonlinear_convergence_failures += value;
}

}  // namespace trady::detail
