#pragma once
// A vector PID controller at a fixed control period, with an exportable integral term.

#include <Eigen/Core>
#include <optional>

namespace trady {

/// Most axes a VectorPid handles; its vectors then live on the stack (no heap in update()).
inline constexpr int kMaxPidAxes = 12;

/// A vector of at most kMaxPidAxes entries, one per controlled axis.
using PidVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxPidAxes, 1>;

/// Per-axis gains and optional symmetric limits of a VectorPid. All vectors have one entry per axis.
struct PidGains {
  Eigen::VectorXd kp;  ///< proportional gain, ≥ 0 [output / error]
  Eigen::VectorXd ki;  ///< integral gain, ≥ 0 [output / (error·s)]
  Eigen::VectorXd kd;  ///< derivative gain, ≥ 0 [output / (error/s)]
  /// Bound on |Ki∫e| per axis, in output units (> 0); none if empty.
  std::optional<Eigen::VectorXd> integral_limit;
  /// Bound on |output| per axis (> 0); none if empty. While an axis is saturated its integral
  /// does not grow further in the saturating direction (conditional integration).
  std::optional<Eigen::VectorXd> output_limit;

  /// The same gains on every one of `axes` axes, without limits.
  static PidGains uniform(int axes, double kp, double ki, double kd);
};

/// u = Kp e + Ki∫e dt + Kd ė per axis, integrated with forward Euler at a fixed period.
///
/// The integral is stored as the integral *term* Ki∫e (in output units), so it survives a change
/// of gains and can be handed from one controller to another (FACTS: on a mode switch only the
/// integral terms carry over; the paper compensates gravity with them alone, equation:des_f).
/// update() integrates first, then forms the output, so the first call already contains Ki e T.
class VectorPid {
 public:
  /// @throws std::invalid_argument if the gain vectors are empty, of different sizes, longer than
  /// kMaxPidAxes, negative or not finite, if a limit is not positive, or if period_s ≤ 0.
  VectorPid(const PidGains& gains, double period_s);

  /// One control cycle with a measured error rate ė (e.g. v_des − v). Returns the output.
  /// @throws std::invalid_argument if a size differs from axes().
  PidVector update(const Eigen::Ref<const Eigen::VectorXd>& error, const Eigen::Ref<const Eigen::VectorXd>& error_rate);
  /// One control cycle with ė from the backward difference of the errors (0 on the first call
  /// after construction or reset()).
  PidVector update(const Eigen::Ref<const Eigen::VectorXd>& error);

  /// The integral term Ki∫e per axis [output units].
  [[nodiscard]] const PidVector& integral_term() const { return integral_term_; }
  /// Replaces the integral term (clamped to the integral limit).
  /// @throws std::invalid_argument on a size mismatch or a non-finite entry.
  void set_integral_term(const Eigen::Ref<const Eigen::VectorXd>& term);
  /// Zeroes the integral and forgets the previous error.
  void reset();

  [[nodiscard]] int axes() const { return static_cast<int>(kp_.size()); }
  [[nodiscard]] double period_s() const { return period_s_; }
  /// The integral gain per axis.
  [[nodiscard]] const PidVector& ki() const { return ki_; }

 private:
  void check_size(const Eigen::Ref<const Eigen::VectorXd>& v, const char* what) const;

  PidVector kp_, ki_, kd_;
  PidVector integral_limit_, output_limit_;  // +∞ where unlimited
  PidVector integral_term_;
  PidVector previous_error_;
  bool has_previous_error_ = false;
  double period_s_;
};

}  // namespace trady
