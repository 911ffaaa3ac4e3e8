#pragma once
// One integrator interface for the simulator's continuous phases (private to the automata
// library): CVODE (BDF or Adams, trady's default) and ARKODE's explicit Runge–Kutta stepper (ERKStep).
//
// The SUNDIALS context is owned by SundialsContext and must outlive every integrator made from it.
// Every handle is owned by RAII; every return code is checked and turned into an exception naming
// the call. The C callbacks catch every exception, store it, return −1 to SUNDIALS, and the
// exception is rethrown after the step returns.

#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <vector>

#include <sundials/sundials_context.h>

#include "trady/automata/simulation_options.hpp"
#include "trady/automata/trace.hpp"
#include "trady/guards/state.hpp"

namespace trady::detail {

/// A failure reported by SUNDIALS (as opposed to an exception thrown by a model callback).
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SundialsContext {
 public:
  SundialsContext();
  ~SundialsContext();
  SundialsContext(const SundialsContext&) = delete;
  SundialsContext& operator=(const SundialsContext&) = delete;
  [[nodiscard]] SUNContext get() const { return context_; }

 private:
  SUNContext context_ = nullptr;
};

/// Right-hand side ẋ = f(t, x) of the current location.
using RhsCallback = std::function<void(double t, ConstStateRef x, StateRef xdot)>;
/// Root functions g_i(t, x), written to `values`.
using RootCallback = std::function<void(double t, ConstStateRef x, std::span<double> values)>;

struct IntegratorSettings {
  Integrator method = Integrator::kBdf;
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-10;
  double max_step_s = 0.0;
  friend bool operator==(const IntegratorSettings&, const IntegratorSettings&) = default;
};

/// How a step ended.
enum class StepResult {
  kStep,      ///< an internal step short of the stop time
  kRoot,      ///< a root function crossed zero in its direction (roots_found() says which)
  kStopTime,  ///< the stop time was reached
};

/// An adaptive integrator for a fixed state dimension with rootfinding and dense output.
class OdeIntegrator {
 public:
  virtual ~OdeIntegrator() = default;
  [[nodiscard]] virtual int dimension() const = 0;
  /// (Re)starts at (t0, x0) with a new right-hand side and root set (directions: +1 rising only,
  /// −1 falling only, 0 both). A root function that is exactly zero at t0 stays inactive until it
  /// moves away from zero (SUNDIALS' rule, which the simulator's root shift relies on).
  virtual void restart(double t0, ConstStateRef x0, RhsCallback rhs, RootCallback roots,
                       const std::vector<int>& directions) = 0;
  /// One internal step not past stop_time; `t_reached` is set to the time reached.
  /// @throws what a callback threw, or a std::runtime_error with SUNDIALS' message on failure.
  virtual StepResult step(double stop_time, double& t_reached) = 0;
  /// The state at the end of the last step (at the root for kRoot).
  [[nodiscard]] virtual ConstStateRef state() const = 0;
  /// Dense output y(t) for t within the last step.
  virtual void interpolate(double t, StateRef y) const = 0;
  /// For the last kRoot: ±1 for a crossing in that direction, 0 otherwise, one per root function.
  [[nodiscard]] virtual std::vector<int> roots_found() const = 0;
  /// Adds this instance's counters since the last restart to `statistics`.
  virtual void accumulate_statistics(SolverStatistics& statistics) const = 0;
};

/// An integrator kept between runs (trady::SolverCarry), with the settings it was made with.
struct SolverCarryState {
  SundialsContext sundials;  // declared before the integrator: outlives it
  std::unique_ptr<OdeIntegrator> integrator;
  IntegratorSettings settings;
  bool inherited = false;  // handed to a new run: its counters were already reported
};

/// The integrator `settings.method` names.
std::unique_ptr<OdeIntegrator> make_integrator(const SundialsContext& context, int dimension,
                                               const IntegratorSettings& settings);

}  // namespace trady::detail
