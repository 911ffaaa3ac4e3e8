#include "trady/automata/trace.hpp"

namespace trady {

std::string_view to_string(RunStatus status) {
  switch (status) {
    case RunStatus::kCompleted:
      return "completed";
    case RunStatus::kZeno:
      return "zeno";
    case RunStatus::kInvariantViolation:
      return "invariant_violation";
    case RunStatus::kEventIterationLimit:
      return "event_iteration_limit";
    case RunStatus::kResetError:
      return "reset_error";
    case RunStatus::kModelError:
      return "model_error";
    case RunStatus::kSolverFailure:
      return "solver_failure";
    case RunStatus::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

}  // namespace trady
