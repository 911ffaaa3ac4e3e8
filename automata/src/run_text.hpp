#pragma once
// How run messages write states and times (one place for the simulator and the discrete semantics).

#include <sstream>
#include <string>

#include "trady/guards/state.hpp"

namespace trady::detail {

/// "[a, b, c]" with 12 significant digits.
inline std::string format_state(ConstStateRef x) {
  std::ostringstream out;
  out.precision(12);
  out << '[';
  for (Eigen::Index i = 0; i < x.size(); ++i) out << (i ? ", " : "") << x[i];
  out << ']';
  return out.str();
}

/// "t s" with 15 significant digits.
inline std::string format_time(double t) {
  std::ostringstream out;
  out.precision(15);
  out << t << " s";
  return out.str();
}

}  // namespace trady::detail
