#pragma once
// The C callbacks both SUNDIALS integrators register (private to the automata library): they call
// the current right-hand side and root functions, catch every exception, store it and return −1 to
// SUNDIALS; the integrator rethrows it after the step returns. SUNDIALS' error messages are kept for
// the exception instead of being printed (only apps/ prints).

#include <exception>
#include <string>

#include <nvector/nvector_serial.h>

#include "ode_integrator.hpp"

namespace trady::detail {

/// The text of a SUNDIALS return-flag name (CVodeGetReturnFlagName, ERKStepGetReturnFlagName return
/// a malloc'ed string), freed here; "?" for none.
[[nodiscard]] std::string take_flag_name(char* name);

class SundialsCallbacks {
 protected:
  explicit SundialsCallbacks(int dimension) : dimension_(dimension) {}

  /// user_data must be this object (as a SundialsCallbacks*).
  static int rhs_trampoline(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data);
  static int root_trampoline(sunrealtype t, N_Vector y, sunrealtype* gout, void* user_data);
  static void error_handler(int code, const char* module, const char* function, char* message, void* user_data);
  /// Before a step: forget the last step's exception and message.
  void clear_pending() {
    pending_exception_ = nullptr;
    last_error_.clear();
  }
  /// After a step: rethrow what a callback threw.
  void rethrow_pending();
  /// "<call> failed with code N (NAME)[: SUNDIALS' message]".
  [[nodiscard]] std::string failure(const char* call, int flag, const std::string& name) const;

  int dimension_;
  int root_count_ = 0;
  long root_calls_ = 0;  // calls of the root functions (each evaluates all of them)
  RhsCallback rhs_;
  RootCallback roots_;
  std::exception_ptr pending_exception_;
  std::string last_error_;
};

}  // namespace trady::detail
