#include "sundials_callbacks.hpp"

#include <cstdlib>
#include <span>
#include <utility>

namespace trady::detail {

int SundialsCallbacks::rhs_trampoline(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* self = static_cast<SundialsCallbacks*>(user_data);
  try {
    Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(y), self->dimension_);
    Eigen::Map<Eigen::VectorXd> xdot(N_VGetArrayPointer(ydot), self->dimension_);
    self->rhs_(t, x, xdot);
    return 0;
  } catch (...) {
    self->pending_exception_ = std::current_exception();
    return -1;
  }
}

int SundialsCallbacks::root_trampoline(sunrealtype t, N_Vector y, sunrealtype* gout, void* user_data) {
  auto* self = static_cast<SundialsCallbacks*>(user_data);
  try {
    Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(y), self->dimension_);
    ++self->root_calls_;
    self->roots_(t, x, std::span<double>(gout, static_cast<std::size_t>(self->root_count_)));
    return 0;
  } catch (...) {
    self->pending_exception_ = std::current_exception();
    return -1;
  }
}

void SundialsCallbacks::error_handler(int, const char* module, const char* function, char* message, void* user_data) {
  auto* self = static_cast<SundialsCallbacks*>(user_data);
  self->last_error_ =
      std::string(module ? module : "") + "::" + (function ? function : "") + ": " + (message ? message : "");
}

void SundialsCallbacks::rethrow_pending() {
  if (pending_exception_) std::rethrow_exception(std::exchange(pending_exception_, nullptr));
}

std::string SundialsCallbacks::failure(const char* call, int flag, const std::string& name) const {
  return std::string(call) + " failed with code " + std::to_string(flag) + " (" + name + ")" +
         (last_error_.empty() ? "" : ": " + last_error_);
}

std::string take_flag_name(char* name) {
  std::string text = name ? name : "?";
  std::free(name);
  return text;
}

}  // namespace trady::detail
