#pragma once
// The random numbers of campaigns and property generators: splitmix64, portable (unlike std::
// distributions, whose algorithms are unspecified), so a campaign draws the same values with every
// standard library, and keyed per run so that a run's draws depend on (seed, index) alone.

#include <cstdint>

namespace trady {

/// splitmix64's output function (Steele, Lea & Flood 2014; the seeding generator of xoshiro).
[[nodiscard]] std::uint64_t mix64(std::uint64_t z);

/// The generator state of run `index` of a campaign with `seed`: splitmix64 of a key mixing both.
[[nodiscard]] std::uint64_t campaign_run_key(std::uint64_t seed, long index);

/// A splitmix64 stream.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t state) : state_(state) {}
  std::uint64_t next();
  /// Uniform in [lo, hi) (lo for lo = hi), from the top 53 bits.
  double uniform(double lo, double hi);
  double symmetric(double half_width) { return uniform(-half_width, half_width); }
  /// Standard normal (Box–Muller on two uniforms in (0, 1]).
  double normal();

 private:
  std::uint64_t state_;
};

}  // namespace trady
