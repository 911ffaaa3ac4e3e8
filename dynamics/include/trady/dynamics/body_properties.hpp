#pragma once
// Mass properties of rigid bodies and their composition by the parallel-axis theorem.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <span>

namespace trady {

/// Mass [kg], centre of mass [m] and inertia about the centre of mass [kg m²] of a rigid body,
/// all expressed in one reference frame (the body's frame unless stated otherwise).
struct BodyProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d center_of_mass_m = Eigen::Vector3d::Zero();
  /// Inertia tensor about center_of_mass_m, axes of the reference frame; symmetric, positive
  /// semi-definite (zero for a point mass).
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();

  /// A point mass m > 0 [kg] at `position_m`. @throws std::invalid_argument for m ≤ 0.
  static BodyProperties point_mass(double mass_kg, const Eigen::Vector3d& position_m);
  /// A homogeneous solid box of mass m > 0 [kg], edge lengths (a, b, c) ≥ 0 [m] along x, y, z,
  /// centred at `center_m`: I = m/12 diag(b² + c², a² + c², a² + b²).
  /// @throws std::invalid_argument for m ≤ 0 or a negative edge.
  static BodyProperties solid_box(double mass_kg, const Eigen::Vector3d& edges_m, const Eigen::Vector3d& center_m);

  /// Inertia [kg m²] about an arbitrary point [m] (parallel-axis theorem):
  /// I_P = I_c + m (‖d‖² 1 − d dᵀ), d = c − P.
  [[nodiscard]] Eigen::Matrix3d inertia_about(const Eigen::Vector3d& point_m) const;

  /// The same body seen from another frame; `pose` is this frame expressed in the target frame:
  /// c ← R c + t, I ← R I Rᵀ. @throws std::invalid_argument for an improper or non-rigid pose.
  [[nodiscard]] BodyProperties transformed(const Eigen::Isometry3d& pose) const;
};

/// The rigid union of bodies given in one frame: total mass, mass-weighted centre of mass, and
/// inertia about that centre by the parallel-axis theorem.
/// @throws std::invalid_argument for no parts or a part with mass ≤ 0.
BodyProperties combine(std::span<const BodyProperties> parts);
/// combine() of two bodies.
BodyProperties combine(const BodyProperties& a, const BodyProperties& b);

/// Checks that a BodyProperties is physically meaningful: m > 0, finite values, I symmetric
/// (1e-12 relative) with eigenvalues ≥ 0 that satisfy the triangle inequalities (within 1e-9
/// relative). @throws std::invalid_argument naming the violated condition.
void validate(const BodyProperties& body);

/// Parts of the TRADY unit model, all in the unit's {CoG} frame (x towards its docking mechanism,
/// z up). The paper gives only the masses (0.94 kg main body + 0.16 kg mechanism, 1.1 kg) and the
/// 0.24 m × 0.24 m body; the split below is our plausible stand-in:
/// - four motors with propellers and ESCs, 0.06 kg each, as point masses at the rotor hubs
///   (±0.12, ±0.12, 0) m;
/// - the core (frame, battery, flight computer), 0.70 kg, a solid box 0.14 × 0.14 × 0.06 m;
/// - the docking mechanism, 0.16 kg, a point mass 0.17 m ahead of the centre, halfway between the
///   rotor line (0.12 m) and the mechanism's tip (kTradyMechanismReach_m);
/// - the core is shifted back by 0.16·0.17/0.70 ≈ 0.039 m (battery placed aft) so that the unit's
///   centre of mass lies at the centre of its rotor square, as table:op_param assumes when it lists
///   the rotors at (±0.12, ±0.12) m in the CoG frame.
/// Result: m = 1.1 kg, CoG (0, 0, 0), I ≈ diag(0.0048, 0.0105, 0.0149) kg m².
inline constexpr double kTradyUnitMass_kg = 1.1;
inline constexpr double kTradyMainBodyMass_kg = 0.94;
inline constexpr double kTradyMechanismMass_kg = 0.16;
inline constexpr double kTradyMotorMass_kg = 0.06;
inline constexpr double kTradyMechanismCenter_m = 0.17;  ///< mechanism's CoG ahead of the unit's CoG [m]
/// How far the docking mechanism reaches ahead of the unit's CoG [m]: the mating plane when docked.
inline constexpr double kTradyMechanismReach_m = 0.20;

/// The parts listed above (4 motors, core, mechanism), in the unit's {CoG} frame.
std::array<BodyProperties, 6> trady_unit_parts();
/// combine(trady_unit_parts()): the mass properties of one TRADY unit.
BodyProperties trady_unit_body();

}  // namespace trady
