#pragma once
// The assembled TRADY: two units docked nose to nose into one rigid octorotor.

#include <Eigen/Geometry>

#include "trady/dynamics/body_properties.hpp"
#include "trady/dynamics/rotor_configuration.hpp"

namespace trady {

/// Distance between the two units' centres of mass when docked [m].
/// Each unit's mechanism reaches kTradyMechanismReach_m = 0.20 m ahead of its CoG and the two
/// mechanisms meet at the mating plane, so d = 2 × 0.20 m. Why 0.20 m: the facing rotor hubs of the
/// two units (at x = ±0.12 m of each unit) are then 0.40 − 0.24 = 0.16 m apart, which leaves about
/// 0.03 m between the tips of two 5-inch (0.127 m) propellers — the paper sizes the mechanism from
/// exactly this rotor clearance (sec:mech_design). With it the assembled configuration's
/// guaranteed torque is τ_min ≈ 2.5 N·m (published 2.8 N·m).
inline constexpr double kTradyDockedDistance_m = 0.40;

/// One unit: its mass properties and its rotors, both in the unit's body frame. The rotor positions
/// are relative to that frame's origin; if body.center_of_mass_m is not zero they are shifted to the
/// CoG where needed.
struct UnitModel {
  BodyProperties body;
  RotorConfiguration rotors;

  /// The TRADY unit: trady_unit_body() and RotorConfiguration::trady_unit().
  static UnitModel trady_unit();
  /// The rotors relative to the unit's centre of mass (the {CoG} frame of equation:allocation).
  [[nodiscard]] RotorConfiguration rotors_about_center_of_mass() const;
};

/// The docked pair. Its {CoG} frame has the female unit's axes and its origin at the pair's centre
/// of mass.
struct AssembledModel {
  BodyProperties body;            ///< mass, CoG = 0, inertia about the CoG, in the assembled {CoG} frame
  RotorConfiguration rotors;      ///< 8 rotors: the female's 1–4, then the male's 1–4, about the pair's CoG
  Eigen::Isometry3d female_pose;  ///< the female unit's body frame in the assembled {CoG} frame
  Eigen::Isometry3d male_pose;    ///< the male unit's body frame in the assembled {CoG} frame
};

/// Docks `male` to `female`: the male is yawed by −π relative to the female and its CoG placed
/// `docked_distance_m` ahead of the female's CoG along the female's +x — the standby pose of
/// equation:standby with d_st shrunk to the docked distance. Mass properties compose by the
/// parallel-axis theorem; rotor positions are re-expressed about the combined CoG.
/// @throws std::invalid_argument for docked_distance_m ≤ 0 or non-finite, an invalid body, or rotor
///         configurations whose σ or λ_max differ.
AssembledModel assemble(const UnitModel& female, const UnitModel& male,
                        double docked_distance_m = kTradyDockedDistance_m);

}  // namespace trady
