#include "trady/dynamics/body_properties.hpp"

#include "trady/dynamics/rotor_configuration.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trady {
namespace {

Eigen::Matrix3d parallel_axis_term(double mass_kg, const Eigen::Vector3d& offset_m) {
  return mass_kg * (offset_m.squaredNorm() * Eigen::Matrix3d::Identity() - offset_m * offset_m.transpose());
}

void require_positive_mass(double mass_kg, const char* what) {
  if (!(mass_kg > 0.0) || !std::isfinite(mass_kg)) {
    throw std::invalid_argument(std::string(what) + ": the mass must be a finite value > 0 [kg], got " +
                                std::to_string(mass_kg));
  }
}

}  // namespace

BodyProperties BodyProperties::point_mass(double mass_kg, const Eigen::Vector3d& position_m) {
  require_positive_mass(mass_kg, "BodyProperties::point_mass");
  return {mass_kg, position_m, Eigen::Matrix3d::Zero()};
}

BodyProperties BodyProperties::solid_box(double mass_kg, const Eigen::Vector3d& edges_m,
                                         const Eigen::Vector3d& center_m) {
  require_positive_mass(mass_kg, "BodyProperties::solid_box");
  if (!edges_m.allFinite() || (edges_m.array() < 0.0).any()) {
    throw std::invalid_argument("BodyProperties::solid_box: edge lengths must be finite and >= 0 [m]");
  }
  const Eigen::Vector3d squared = edges_m.cwiseAbs2();
  const Eigen::Vector3d diagonal(squared.y() + squared.z(), squared.x() + squared.z(), squared.x() + squared.y());
  return {mass_kg, center_m, (mass_kg / 12.0) * diagonal.asDiagonal().toDenseMatrix()};
}

Eigen::Matrix3d BodyProperties::inertia_about(const Eigen::Vector3d& point_m) const {
  return inertia_kgm2 + parallel_axis_term(mass_kg, center_of_mass_m - point_m);
}

BodyProperties BodyProperties::transformed(const Eigen::Isometry3d& pose) const {
  const Eigen::Matrix3d rotation = pose.linear();
  if (!pose.matrix().allFinite() || (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm() > 1e-9 ||
      rotation.determinant() < 0.0) {
    throw std::invalid_argument(
        "BodyProperties::transformed: the pose must be a proper rigid transform (rotation with determinant +1)");
  }
  return {mass_kg, pose * center_of_mass_m, rotation * inertia_kgm2 * rotation.transpose()};
}

BodyProperties combine(std::span<const BodyProperties> parts) {
  if (parts.empty()) {
    throw std::invalid_argument("combine: give at least one body");
  }
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for (const BodyProperties& part : parts) {
    require_positive_mass(part.mass_kg, "combine");
    mass += part.mass_kg;
    first_moment += part.mass_kg * part.center_of_mass_m;
  }
  const Eigen::Vector3d center = first_moment / mass;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (const BodyProperties& part : parts) {
    inertia += part.inertia_about(center);
  }
  return {mass, center, 0.5 * (inertia + inertia.transpose())};
}

BodyProperties combine(const BodyProperties& a, const BodyProperties& b) {
  const std::array<BodyProperties, 2> parts = {a, b};
  return combine(parts);
}

void validate(const BodyProperties& body) {
  require_positive_mass(body.mass_kg, "BodyProperties");
  if (!body.center_of_mass_m.allFinite() || !body.inertia_kgm2.allFinite()) {
    throw std::invalid_argument("BodyProperties: centre of mass and inertia must be finite");
  }
  const Eigen::Matrix3d& inertia = body.inertia_kgm2;
  const double size = std::max(inertia.norm(), 1e-300);
  if ((inertia - inertia.transpose()).norm() > 1e-12 * size) {
    throw std::invalid_argument("BodyProperties: the inertia tensor must be symmetric");
  }
  const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  const double tolerance = 1e-9 * size;
  if ((principal.array() < -tolerance).any()) {
    throw std::invalid_argument("BodyProperties: the inertia tensor must be positive semi-definite");
  }
  // Ascending eigenvalues: the triangle inequality I3 <= I1 + I2 is the only one that can fail.
  if (principal[2] > principal[0] + principal[1] + tolerance) {
    throw std::invalid_argument(
        "BodyProperties: the principal moments violate the triangle inequality (I3 <= I1 + I2); no mass "
        "distribution has this inertia");
  }
}

std::array<BodyProperties, 6> trady_unit_parts() {
  constexpr double a = kTradyRotorArm_m;
  constexpr double core_mass = kTradyMainBodyMass_kg - 4.0 * kTradyMotorMass_kg;
  constexpr double core_offset = -kTradyMechanismMass_kg * kTradyMechanismCenter_m / core_mass;
  return {
      BodyProperties::point_mass(kTradyMotorMass_kg, {a, a, 0.0}),
      BodyProperties::point_mass(kTradyMotorMass_kg, {-a, a, 0.0}),
      BodyProperties::point_mass(kTradyMotorMass_kg, {-a, -a, 0.0}),
      BodyProperties::point_mass(kTradyMotorMass_kg, {a, -a, 0.0}),
      BodyProperties::solid_box(core_mass, {0.14, 0.14, 0.06}, {core_offset, 0.0, 0.0}),
      BodyProperties::point_mass(kTradyMechanismMass_kg, {kTradyMechanismCenter_m, 0.0, 0.0}),
  };
}

BodyProperties trady_unit_body() {
  const std::array<BodyProperties, 6> parts = trady_unit_parts();
  return combine(parts);
}

}  // namespace trady
