#pragma once
// Generators of reals on a fixed grid, shared by the verification property cases: uniform whatever
// RapidCheck's size (which would otherwise squeeze early cases towards the centre), shrinking
// towards a chosen value.

#include <rapidcheck.h>

namespace trady::property_support {

inline constexpr int kGridSteps = 1 << 20;

/// center ± half_range on a grid of 2^20 steps per side; shrinks towards the center.
inline rc::Gen<double> around(double center, double half_range) {
  return rc::gen::apply(
      [=](int steps, bool negative) {
        const double offset = half_range * static_cast<double>(steps) / kGridSteps;
        return negative ? center - offset : center + offset;
      },
      rc::gen::resize(rc::kNominalSize, rc::gen::inRange(0, kGridSteps + 1)), rc::gen::arbitrary<bool>());
}

/// lower + [0, range] on a grid of 2^20 steps; shrinks towards `lower` (clocks towards 0 s).
inline rc::Gen<double> up_from(double lower, double range) {
  return rc::gen::map(rc::gen::resize(rc::kNominalSize, rc::gen::inRange(0, kGridSteps + 1)),
                      [=](int steps) { return lower + range * static_cast<double>(steps) / kGridSteps; });
}

}  // namespace trady::property_support
