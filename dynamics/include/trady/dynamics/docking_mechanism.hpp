#pragma once
// The docking mechanism's contact forces between the female unit (which carries the drogue, a cone)
// and the male (which carries the probe): cone guidance, the switched magnet's pull, and the seat.
//
// NOT from the paper. The paper gives only the geometry: a drogue of radius 5 cm that absorbs lateral
// errors within ±2.5 cm, its inner slope about 35°, and a magnet that holds the probe. This is a
// smooth stand-in so that the last centimetres of docking can be simulated; every term is continuous
// in the state because it goes into an ODE right-hand side integrated by CVODE.
//
// Everything is in the female's {CoG} frame {F} (x towards its mechanism); the caller rotates to and
// from {W}. With d the male CoG in {F}, ḋ its rate in {F}:
//   gap     g = d_x − docked_distance (0 when seated, > 0 before, < 0 when pressed into the seat)
//   lateral ρ = (d_y, d_z), ρ̇ = (ḋ_y, ḋ_z)
//   s(g) = 1 − (3u² − 2u³), u = clamp(g / depth, 0, 1)   C¹: 1 for g ≤ 0, 0 for g ≥ depth
//   ℓ(ρ) = 1 − (3v² − 2v³), v = clamp((‖ρ‖ − r_c) / band, 0, 1), band = min(0.1 r_c, r_d − r_c)
//          C¹: 1 inside the capture radius r_c, 0 beyond r_c + band (never beyond the drogue radius r_d)
// and the force on the male (the female feels the opposite) is the sum of
//   guidance  F_yz = −s(g) ℓ(ρ) (k_g ρ + c_g ρ̇)                      (pulls the probe onto the axis)
//   magnet    F_x  = −F_m w(g) ℓ(ρ) when switched on, w(g) = 1 (g ≤ 0), (1 − g/range)² (0 < g < range),
//                    0 (g ≥ range)                                   (pulls the male into the seat)
//   seat      F_x  = ℓ(ρ) max(0, k_s δ − c_s h(δ) ġ), δ = max(0, −g), h(δ) = min(1, δ / seat_damping_depth)
//                    (pushes back only, never pulls; the damping ramps in over the first
//                    seat_damping_depth of penetration so the force is continuous at first contact,
//                    where ġ ≠ 0)
// The force is exactly zero for g ≥ depth (and the magnet off or g ≥ range) and for ‖ρ‖ ≥ r_c + band:
// a probe that missed the capture region touches neither the cone nor the seat (collisions of the
// airframes themselves are not modelled).
// Defaults: 1 N of guidance at the capture radius in the seat; the magnet's 3 N holds the seat at
// δ = 7.5 mm; the seat's damping ratio is about 0.5 with the male's reduced mass of 0.55 kg.

#include <Eigen/Core>

namespace trady {

/// Parameters of the docking mechanism; lengths [m], stiffnesses [N/m], damping [N s/m], force [N].
struct DockingMechanismParameters {
  double docked_distance_m = 0.40;           ///< male CoG x in {F} when seated (kTradyDockedDistance_m)
  double drogue_radius_m = 0.05;             ///< the cone's mouth; bounds the lateral fade band
  double capture_radius_m = 0.025;           ///< lateral error within which guidance and magnet act fully
  double drogue_depth_m = 0.03;              ///< guidance starts at g = depth and is full at the seat
  double guidance_stiffness_n_per_m = 40.0;  ///< k_g
  double guidance_damping_n_s_per_m = 4.0;   ///< c_g
  double magnet_force_n = 3.0;               ///< F_m, the pull when seated
  double magnet_range_m = 0.01;              ///< the pull vanishes at and beyond g = range
  double seat_stiffness_n_per_m = 400.0;     ///< k_s
  double seat_damping_n_s_per_m = 15.0;      ///< c_s
  double seat_damping_depth_m = 0.001;       ///< penetration over which the seat damping ramps in
};

/// @throws std::invalid_argument naming the field: any value not finite and > 0, or a capture
///         radius not below the drogue radius.
void validate(const DockingMechanismParameters& parameters);

/// The gap g = d_x − docked_distance [m] for the male CoG at d [m] in {F}.
double docking_gap(const DockingMechanismParameters& parameters, const Eigen::Vector3d& relative_position_m);

/// The three contributions to the force on the male, in {F} [N].
struct DockingMechanismForces {
  Eigen::Vector3d guidance_n = Eigen::Vector3d::Zero();  ///< lateral (y, z) only
  Eigen::Vector3d magnet_n = Eigen::Vector3d::Zero();    ///< along −x only
  Eigen::Vector3d seat_n = Eigen::Vector3d::Zero();      ///< along +x only
  [[nodiscard]] Eigen::Vector3d total() const { return guidance_n + magnet_n + seat_n; }
};

/// The force on the male split by cause (see the file comment). `parameters` must pass validate()
/// (not re-checked here: this is on the ODE right-hand side). Pure and allocation-free.
/// relative_position_m: the male CoG in {F} [m]; relative_velocity_mps: its rate in {F} [m/s];
/// magnet_on: whether the switched magnet is engaged.
DockingMechanismForces docking_mechanism_forces(const DockingMechanismParameters& parameters,
                                                const Eigen::Vector3d& relative_position_m,
                                                const Eigen::Vector3d& relative_velocity_mps, bool magnet_on);

/// docking_mechanism_forces(...).total(): the force on the male in {F} [N]; the female feels the
/// opposite.
Eigen::Vector3d docking_mechanism_force(const DockingMechanismParameters& parameters,
                                        const Eigen::Vector3d& relative_position_m,
                                        const Eigen::Vector3d& relative_velocity_mps, bool magnet_on);

/// True when the probe is inside the drogue and captured: g < depth and ‖ρ‖ ≤ capture radius (the
/// guidance acts at full lateral strength).
bool probe_in_drogue(const DockingMechanismParameters& parameters, const Eigen::Vector3d& relative_position_m);

/// True when the probe sits in the seat: g ≤ 0 and ‖ρ‖ ≤ capture radius.
bool probe_seated(const DockingMechanismParameters& parameters, const Eigen::Vector3d& relative_position_m);

}  // namespace trady
