#include "erk_integrator.hpp"

#include <cstdlib>
#include <stdexcept>
#include <utility>

namespace trady::detail {
namespace {

void check_arkode(int flag, const char* call) {
  if (flag >= 0) return;
  throw SolverError(std::string(call) + " failed with code " + std::to_string(flag) + " (" +
                    take_flag_name(ERKStepGetReturnFlagName(flag)) + ")");
}

ARKODE_ERKTableID table_of(Integrator method) {
  switch (method) {
    case Integrator::kErkBogackiShampine:
      return ARKODE_BOGACKI_SHAMPINE_4_2_3;
    case Integrator::kErkDormandPrince:
      return ARKODE_DORMAND_PRINCE_7_4_5;
    case Integrator::kErkVerner:
      return ARKODE_VERNER_8_5_6;
    default:
      throw std::invalid_argument("ErkIntegrator: '" + std::string(to_string(method)) + "' is not an ERK method");
  }
}

}  // namespace

ErkIntegrator::ErkIntegrator(const SundialsContext& context, int dimension, const IntegratorSettings& settings)
    : SundialsCallbacks(dimension),
      storage_(StateVector::Zero(dimension)),
      dense_storage_(StateVector::Zero(dimension)) {
  if (dimension <= 0) throw std::invalid_argument("ErkIntegrator: dimension must be positive");
  const ARKODE_ERKTableID table = table_of(settings.method);
  SUNContext ctx = context.get();
  y_.reset(N_VMake_Serial(dimension, storage_.data(), ctx));
  dense_.reset(N_VMake_Serial(dimension, dense_storage_.data(), ctx));
  if (!y_ || !dense_) throw std::runtime_error("N_VMake_Serial failed");
  memory_.reset(ERKStepCreate(&ErkIntegrator::rhs_trampoline, 0.0, y_.get(), ctx));
  if (!memory_) throw std::runtime_error("ERKStepCreate failed");
  void* mem = memory_.get();
  check_arkode(ERKStepSetErrHandlerFn(mem, &ErkIntegrator::error_handler, static_cast<SundialsCallbacks*>(this)),
               "ERKStepSetErrHandlerFn");
  check_arkode(ERKStepSetUserData(mem, static_cast<SundialsCallbacks*>(this)), "ERKStepSetUserData");
  check_arkode(ERKStepSetTableNum(mem, table), "ERKStepSetTableNum");
  check_arkode(ERKStepSStolerances(mem, settings.relative_tolerance, settings.absolute_tolerance),
               "ERKStepSStolerances");
  // The simulator bounds the steps of the whole run itself (SimulationOptions::max_steps).
  check_arkode(ERKStepSetMaxNumSteps(mem, -1), "ERKStepSetMaxNumSteps");
  if (settings.max_step_s > 0.0) check_arkode(ERKStepSetMaxStep(mem, settings.max_step_s), "ERKStepSetMaxStep");
}

ErkIntegrator::~ErkIntegrator() {
  memory_.reset();
  y_.reset();
  dense_.reset();
}

SolverStatistics ErkIntegrator::counters() const {
  SolverStatistics s;
  void* mem = memory_.get();
  long value = 0;
  if (ERKStepGetNumSteps(mem, &value) >= 0) s.steps = value;
  if (ERKStepGetNumRhsEvals(mem, &value) >= 0) s.rhs_evaluations = value;
  s.root_evaluations = root_calls_;  // ERKStepRootInit restarts ARKODE's own count
  if (ERKStepGetNumErrTestFails(mem, &value) >= 0) s.error_test_failures = value;
  return s;
}

void ErkIntegrator::restart(double t0, ConstStateRef x0, RhsCallback rhs, RootCallback roots,
                            const std::vector<int>& directions) {
  if (x0.size() != dimension_) {
    throw std::invalid_argument("ErkIntegrator::restart: state has " + std::to_string(x0.size()) +
                                " components, solver has " + std::to_string(dimension_));
  }
  rhs_ = std::move(rhs);
  roots_ = std::move(roots);
  storage_ = x0;
  void* mem = memory_.get();
  check_arkode(ERKStepReset(mem, t0, y_.get()), "ERKStepReset");
  if (!roots_initialized_ || directions != directions_) {
    root_count_ = static_cast<int>(directions.size());
    check_arkode(ERKStepRootInit(mem, root_count_, root_count_ > 0 ? &ErkIntegrator::root_trampoline : nullptr),
                 "ERKStepRootInit");
    roots_initialized_ = true;
    directions_ = directions;
    if (root_count_ > 0) {
      std::vector<int> dirs = directions;
      check_arkode(ERKStepSetRootDirection(mem, dirs.data()), "ERKStepSetRootDirection");
      // Needs the root memory ERKStepRootInit makes.
      check_arkode(ERKStepSetNoInactiveRootWarn(mem), "ERKStepSetNoInactiveRootWarn");
    }
  }
  baseline_ = counters();
}

StepResult ErkIntegrator::step(double stop_time, double& t_reached) {
  void* mem = memory_.get();
  check_arkode(ERKStepSetStopTime(mem, stop_time), "ERKStepSetStopTime");
  clear_pending();
  const int flag = ERKStepEvolve(mem, stop_time, y_.get(), &t_reached, ARK_ONE_STEP);
  rethrow_pending();
  if (flag < 0) throw SolverError(failure("ERKStepEvolve", flag, take_flag_name(ERKStepGetReturnFlagName(flag))));
  return flag == ARK_ROOT_RETURN    ? StepResult::kRoot
         : flag == ARK_TSTOP_RETURN ? StepResult::kStopTime
                                    : StepResult::kStep;
}

ConstStateRef ErkIntegrator::state() const { return storage_; }

void ErkIntegrator::interpolate(double t, StateRef y) const {
  check_arkode(ERKStepGetDky(memory_.get(), t, 0, dense_.get()), "ERKStepGetDky");
  y = dense_storage_;
}

std::vector<int> ErkIntegrator::roots_found() const {
  std::vector<int> found(static_cast<std::size_t>(root_count_), 0);
  if (root_count_ > 0) check_arkode(ERKStepGetRootInfo(memory_.get(), found.data()), "ERKStepGetRootInfo");
  return found;
}

void ErkIntegrator::accumulate_statistics(SolverStatistics& s) const {
  const SolverStatistics now = counters();
  s.steps += now.steps - baseline_.steps;
  s.rhs_evaluations += now.rhs_evaluations - baseline_.rhs_evaluations;
  s.root_evaluations += now.root_evaluations - baseline_.root_evaluations;
  s.error_test_failures += now.error_test_failures - baseline_.error_test_failures;
}

}  // namespace trady::detail
