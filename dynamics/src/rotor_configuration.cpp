#include "trady/dynamics/rotor_configuration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace trady {
namespace {

std::string rotor_label(std::size_t index) { return "rotor " + std::to_string(index + 1); }

// Throws unless `pose` is a proper rigid transform (orthonormal linear part with determinant +1).
void require_rigid(const Eigen::Isometry3d& pose, const char* what) {
  const Eigen::Matrix3d rotation = pose.linear();
  const double orthogonality_error = (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm();
  if (!pose.matrix().allFinite() || orthogonality_error > 1e-9 || rotation.determinant() < 0.0) {
    throw std::invalid_argument(std::string(what) +
                                ": the pose must be a proper rigid transform (rotation with determinant +1 and a "
                                "translation); build it from an Eigen::AngleAxisd or a unit quaternion");
  }
}

/// How far from 1 a direction's computed norm may be for the direction to count as unit (4 ulp).
constexpr double kUnitNormTolerance = 4.0 * std::numeric_limits<double>::epsilon();

bool nearly_equal(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max({1.0, std::abs(a), std::abs(b)}); }

}  // namespace

Eigen::Vector3d rotor_direction(double polar_angle_rad, double azimuth_rad) {
  const double s = std::sin(polar_angle_rad);
  return {s * std::cos(azimuth_rad), s * std::sin(azimuth_rad), std::cos(polar_angle_rad)};
}

Eigen::Vector2d rotor_angles(const Eigen::Vector3d& direction) {
  const double norm = direction.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) {
    throw std::invalid_argument("rotor_angles: the direction must be a finite, non-zero vector");
  }
  const Eigen::Vector3d u = direction / norm;
  return {std::acos(std::clamp(u.z(), -1.0, 1.0)), std::atan2(u.y(), u.x())};
}

RotorConfiguration::RotorConfiguration(std::vector<Rotor> rotors, double counter_torque_coefficient_m,
                                       double max_thrust_n)
    : rotors_(std::move(rotors)),
      counter_torque_coefficient_m_(counter_torque_coefficient_m),
      max_thrust_n_(max_thrust_n) {
  if (rotors_.empty()) {
    throw std::invalid_argument("RotorConfiguration: give at least one rotor");
  }
  if (!std::isfinite(counter_torque_coefficient_m_)) {
    throw std::invalid_argument("RotorConfiguration: the counter-torque coefficient sigma [m] must be finite");
  }
  if (!(max_thrust_n_ > 0.0) || !std::isfinite(max_thrust_n_)) {
    throw std::invalid_argument(
        "RotorConfiguration: the maximum thrust lambda_max must be a finite value > 0 [N], got " +
        std::to_string(max_thrust_n_));
  }
  const auto n = rotors_.size();
  allocation_without_counter_torque_.resize(6, static_cast<Eigen::Index>(n));
  allocation_with_counter_torque_.resize(6, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    Rotor& rotor = rotors_[i];
    if (!rotor.position_m.allFinite()) {
      throw std::invalid_argument("RotorConfiguration: " + rotor_label(i) + " has a non-finite position");
    }
    const double norm = rotor.direction.norm();
    if (!(norm > 1e-12) || !std::isfinite(norm)) {
      throw std::invalid_argument("RotorConfiguration: " + rotor_label(i) +
                                  " needs a finite, non-zero thrust direction u_i");
    }
    if (rotor.spin != 1 && rotor.spin != -1) {
      throw std::invalid_argument("RotorConfiguration: " + rotor_label(i) + " has spin " + std::to_string(rotor.spin) +
                                  "; use +1 (spinning along +u_i) or -1");
    }
    // Normalised only when it is not unit already: dividing by a norm that rounds to 1 ± 1 ulp
    // changes the last bit of about a third of all unit vectors, so normalising is not idempotent,
    // and a direction read back from a written scenario (scenarios/) or copied into a new
    // configuration would not come back bit for bit. 4 ulp covers the rounding of a normalised
    // vector's norm (≤ 1.5 ulp) and of sin/cos in rotor_direction().
    if (std::abs(norm - 1.0) > kUnitNormTolerance) rotor.direction /= norm;
    const auto column = static_cast<Eigen::Index>(i);
    const Eigen::Vector3d moment = rotor.position_m.cross(rotor.direction);
    allocation_without_counter_torque_.col(column) << rotor.direction, moment;
    allocation_with_counter_torque_.col(column) << rotor.direction,
        moment + counter_torque_coefficient_m_ * rotor.spin * rotor.direction;
  }
}

RotorConfiguration RotorConfiguration::from_angles(const std::vector<Eigen::Vector3d>& positions_m,
                                                   const std::vector<Eigen::Vector2d>& angles_rad,
                                                   const std::vector<int>& spins, double counter_torque_coefficient_m,
                                                   double max_thrust_n) {
  if (positions_m.size() != angles_rad.size() || positions_m.size() != spins.size()) {
    throw std::invalid_argument(
        "RotorConfiguration::from_angles: give as many positions (" + std::to_string(positions_m.size()) +
        "), angle pairs (" + std::to_string(angles_rad.size()) + ") and spins (" + std::to_string(spins.size()) + ")");
  }
  std::vector<Rotor> rotors(positions_m.size());
  for (std::size_t i = 0; i < rotors.size(); ++i) {
    rotors[i].position_m = positions_m[i];
    rotors[i].direction = rotor_direction(angles_rad[i][0], angles_rad[i][1]);
    rotors[i].spin = spins[i];
  }
  return {std::move(rotors), counter_torque_coefficient_m, max_thrust_n};
}

RotorConfiguration RotorConfiguration::trady_unit() {
  constexpr double a = kTradyRotorArm_m;
  const std::vector<Eigen::Vector3d> positions = {{a, a, 0.0}, {-a, a, 0.0}, {-a, -a, 0.0}, {a, -a, 0.0}};
  const std::vector<Eigen::Vector2d> angles = {{0.45, 0.73}, {0.52, -2.1}, {0.52, 2.1}, {0.45, -0.73}};
  const std::vector<int> spins = {-1, 1, -1, 1};
  return from_angles(positions, angles, spins, kTradyCounterTorqueCoefficient_m, kTradyMaxThrust_n);
}

RotorConfiguration RotorConfiguration::transformed(const Eigen::Isometry3d& pose) const {
  require_rigid(pose, "RotorConfiguration::transformed");
  std::vector<Rotor> moved = rotors_;
  for (Rotor& rotor : moved) {
    rotor.position_m = pose * rotor.position_m;
    rotor.direction = pose.linear() * rotor.direction;
  }
  return {std::move(moved), counter_torque_coefficient_m_, max_thrust_n_};
}

RotorConfiguration RotorConfiguration::combine(const RotorConfiguration& a, const Eigen::Isometry3d& pose_of_a,
                                               const RotorConfiguration& b, const Eigen::Isometry3d& pose_of_b) {
  if (!nearly_equal(a.counter_torque_coefficient_m_, b.counter_torque_coefficient_m_) ||
      !nearly_equal(a.max_thrust_n_, b.max_thrust_n_)) {
    throw std::invalid_argument(
        "RotorConfiguration::combine: both configurations must share sigma and lambda_max (got sigma " +
        std::to_string(a.counter_torque_coefficient_m_) + " vs " + std::to_string(b.counter_torque_coefficient_m_) +
        " m, lambda_max " + std::to_string(a.max_thrust_n_) + " vs " + std::to_string(b.max_thrust_n_) + " N)");
  }
  const RotorConfiguration placed_a = a.transformed(pose_of_a);
  const RotorConfiguration placed_b = b.transformed(pose_of_b);
  std::vector<Rotor> rotors = placed_a.rotors_;
  rotors.insert(rotors.end(), placed_b.rotors_.begin(), placed_b.rotors_.end());
  return {std::move(rotors), a.counter_torque_coefficient_m_, a.max_thrust_n_};
}

Eigen::Matrix<double, 3, Eigen::Dynamic> RotorConfiguration::translational_allocation() const {
  return allocation_without_counter_torque_.topRows<3>();
}

Eigen::Matrix<double, 3, Eigen::Dynamic> RotorConfiguration::rotational_allocation(CounterTorque counter_torque) const {
  return allocation(counter_torque).bottomRows<3>();
}

const Eigen::Matrix<double, 6, Eigen::Dynamic>& RotorConfiguration::allocation(CounterTorque counter_torque) const {
  return counter_torque == CounterTorque::kInclude ? allocation_with_counter_torque_
                                                   : allocation_without_counter_torque_;
}

Wrench RotorConfiguration::wrench(const Eigen::Ref<const Eigen::VectorXd>& thrusts_n,
                                  CounterTorque counter_torque) const {
  if (thrusts_n.size() != size()) {
    throw std::invalid_argument("RotorConfiguration::wrench: expected " + std::to_string(size()) + " thrusts, got " +
                                std::to_string(thrusts_n.size()));
  }
  const double sigma = counter_torque == CounterTorque::kInclude ? counter_torque_coefficient_m_ : 0.0;
  Wrench total;
  for (std::size_t i = 0; i < rotors_.size(); ++i) {
    const Rotor& rotor = rotors_[i];
    const Eigen::Vector3d force = thrusts_n[static_cast<Eigen::Index>(i)] * rotor.direction;
    total.force_n += force;
    total.torque_nm += rotor.position_m.cross(force) + sigma * rotor.spin * force;
  }
  return total;
}

bool RotorConfiguration::is_feasible(const Eigen::Ref<const Eigen::VectorXd>& thrusts_n, double tolerance_n) const {
  if (thrusts_n.size() != size()) {
    return false;
  }
  return (thrusts_n.array() >= -tolerance_n).all() && (thrusts_n.array() <= max_thrust_n_ + tolerance_n).all();
}

}  // namespace trady
