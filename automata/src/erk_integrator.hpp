#pragma once
// RAII ownership of one ARKODE ERKStep instance: an explicit adaptive Runge–Kutta method (private to
// the automata library). A one-step method restarts for free: at a time event (same location) the
// state is reset with ERKStepReset, which keeps the step size, where CVODE's multistep methods climb
// back from order 1 after every CVodeReInit.

#include <exception>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>

#include "ode_integrator.hpp"
#include "sundials_callbacks.hpp"

namespace trady::detail {

class ErkIntegrator final : public OdeIntegrator, private SundialsCallbacks {
 public:
  /// settings.method must be one of the ERK methods (its Butcher table).
  ErkIntegrator(const SundialsContext& context, int dimension, const IntegratorSettings& settings);
  ~ErkIntegrator() override;
  ErkIntegrator(const ErkIntegrator&) = delete;
  ErkIntegrator& operator=(const ErkIntegrator&) = delete;

  [[nodiscard]] int dimension() const override { return dimension_; }
  /// ERKStepReset at (t0, x0) (the step size is kept), then ERKStepRootInit and
  /// ERKStepSetRootDirection when the root set changed.
  void restart(double t0, ConstStateRef x0, RhsCallback rhs, RootCallback roots,
               const std::vector<int>& directions) override;
  /// ERKStepSetStopTime (ARKODE disables the stop time once reached), then one ARK_ONE_STEP.
  StepResult step(double stop_time, double& t_reached) override;
  [[nodiscard]] ConstStateRef state() const override;
  /// ERKStepGetDky, k = 0.
  void interpolate(double t, StateRef y) const override;
  [[nodiscard]] std::vector<int> roots_found() const override;
  /// ARKODE's counters since the last restart (ERKStepReset keeps counting: differences are taken).
  void accumulate_statistics(SolverStatistics& statistics) const override;

 private:
  [[nodiscard]] SolverStatistics counters() const;

  struct NVectorDeleter {
    void operator()(N_Vector v) const { N_VDestroy(v); }
  };
  struct ArkodeDeleter {
    void operator()(void* mem) const { ERKStepFree(&mem); }
  };

  bool roots_initialized_ = false;
  std::vector<int> directions_;
  SolverStatistics baseline_;  // the counters at the last restart
  StateVector storage_;        // owned here, wrapped by N_VMake_Serial so SUNDIALS never frees it
  std::unique_ptr<std::remove_pointer_t<N_Vector>, NVectorDeleter> y_;
  StateVector dense_storage_;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, NVectorDeleter> dense_;
  std::unique_ptr<void, ArkodeDeleter> memory_;
};

}  // namespace trady::detail
