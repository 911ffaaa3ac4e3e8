#pragma once
// Where the executor gets each unit's pose and twist: motion capture and IMU on the robot, the
// simulated plant in software-in-the-loop runs.

#include <array>
#include "trady/dynamics/newton_euler.hpp"

#include "trady/hal/device.hpp"
#include "trady/robot/mission.hpp"

namespace trady::hal {

/// Both units' 13-states ([position, velocity, quaternion wxyz, body rates] as in
/// RigidBodyStateVector) in {W}, with the time they were measured.
struct StateSample {
  double stamp_s = 0.0;  ///< measurement time on the executor's clock [s]
  RigidBodyStateVector female = RigidBodyStateVector::Zero();
  RigidBodyStateVector male = RigidBodyStateVector::Zero();
  /// While the units are locked together the estimator may track the pair as one body (its CoG
  /// 13-state); without it the executor derives the pair from the female's state.
  bool has_pair = false;
  RigidBodyStateVector pair = RigidBodyStateVector::Zero();
  /// The rotors' thrust states [N] (female's four, then the male's), where the source knows them
  /// (the simulated plant; ESC telemetry). Without them the executor takes the commanded thrusts.
  bool has_rotor_thrusts = false;
  std::array<double, MissionLayout::kRotors> rotor_thrust_n{};
  /// The FSM's location and assembly clocks [s] as a simulated world integrated them (software in
  /// the loop: the plant carries copies, SimulatedWorld::follow_automaton). Never from a sensor.
  bool has_clocks = false;
  double location_clock_s = 0.0;
  double assembly_clock_s = 0.0;
};

class StateSource : public Device {
 public:
  using Device::Device;
  /// The newest sample; kTimeout when none has arrived since the last read (the previous one is
  /// left in `sample`), kDisconnected when the link is gone.
  virtual HalStatus read(StateSample& sample) noexcept = 0;
};

}  // namespace trady::hal
