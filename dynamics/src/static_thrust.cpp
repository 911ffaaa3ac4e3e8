#include "trady/dynamics/static_thrust.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trady {

Eigen::Matrix3d minimal_rotation_to_z(const Eigen::Vector3d& force) {
  const double norm = force.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) {
    throw std::invalid_argument("minimal_rotation_to_z: the force must be finite and non-zero");
  }
  const Eigen::Vector3d direction = force / norm;
  if (direction.z() < -1.0 + 1e-12) {
    throw std::invalid_argument(
        "minimal_rotation_to_z: the force points straight down, so no unique least rotation maps it to +z");
  }
  return Eigen::Quaterniond::FromTwoVectors(direction, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

StaticHover static_hover(const RotorConfiguration& rotors, double mass_kg, StaticThrustMethod method,
                         CounterTorque counter_torque, double gravity_mps2) {
  if (!(mass_kg > 0.0) || !std::isfinite(mass_kg)) {
    throw std::invalid_argument("static_hover: the mass must be a finite value > 0 [kg], got " +
                                std::to_string(mass_kg));
  }
  if (!(gravity_mps2 > 0.0) || !std::isfinite(gravity_mps2)) {
    throw std::invalid_argument("static_hover: gravity must be a finite value > 0 [m/s^2], got " +
                                std::to_string(gravity_mps2));
  }
  const double weight_n = mass_kg * gravity_mps2;
  const Eigen::Matrix<double, 3, Eigen::Dynamic> q_tran = rotors.translational_allocation();
  const Eigen::Matrix<double, 3, Eigen::Dynamic> q_rot = rotors.rotational_allocation(counter_torque);
  const Eigen::Index n = rotors.size();

  Eigen::VectorXd lambda;
  if (method == StaticThrustMethod::kUniform) {
    lambda = Eigen::VectorXd::Ones(n);
  } else {
    Eigen::MatrixXd system(4, n);
    system.topRows(3) = q_rot;
    system.row(3) = q_tran.row(2);
    Eigen::Vector4d right_hand_side(0.0, 0.0, 0.0, weight_n);
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition(system);
    decomposition.setThreshold(1e-10);
    if (decomposition.rank() < 4) {
      throw std::invalid_argument("static_hover (least norm): the 4x" + std::to_string(n) +
                                  " system [Q_rot; z^T Q_tran] has rank " + std::to_string(decomposition.rank()) +
                                  "; the rotors cannot balance torque while lifting. Use at least 4 rotors in a "
                                  "non-degenerate layout, or StaticThrustMethod::kUniform");
    }
    lambda = decomposition.solve(right_hand_side);
  }
  const Eigen::Vector3d unscaled_force = q_tran * lambda;
  if (!(unscaled_force.z() > 1e-12 * std::max(1.0, unscaled_force.norm()))) {
    throw std::invalid_argument(
        "static_hover: these thrusts give no upward force in the CoG frame; check that the rotor directions u_i "
        "point up (positive z)");
  }
  lambda *= weight_n / unscaled_force.norm();

  StaticHover hover;
  hover.lambda_s_n = lambda;
  hover.hover_force_n = q_tran * lambda;
  hover.torque_residual_nm = q_rot * lambda;
  hover.rotation_c = minimal_rotation_to_z(hover.hover_force_n);
  hover.q_tran_c = hover.rotation_c * q_tran;
  hover.q_rot_c = hover.rotation_c * q_rot;
  const Eigen::Vector3d direction = hover.hover_force_n.normalized();
  hover.tilt_about_x_rad = std::atan2(-direction.y(), std::hypot(direction.x(), direction.z()));
  hover.tilt_about_y_rad = std::atan2(direction.x(), direction.z());
  hover.feasible = rotors.is_feasible(lambda);
  return hover;
}

}  // namespace trady
