#include "trady/verification/random_keys.hpp"

#include <cmath>
#include <numbers>

namespace trady {
namespace {
constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;
}

std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t campaign_run_key(std::uint64_t seed, long index) {
  return mix64(mix64(seed + kGolden) ^ (static_cast<std::uint64_t>(index) * kGolden + 0xD1B54A32D192ED03ULL));
}

std::uint64_t SplitMix64::next() { return mix64(state_ += kGolden); }

double SplitMix64::uniform(double lo, double hi) {
  const double u = static_cast<double>(next() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

double SplitMix64::normal() {
  const double u1 = 1.0 - uniform(0.0, 1.0);  // (0, 1]
  const double u2 = uniform(0.0, 1.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace trady
