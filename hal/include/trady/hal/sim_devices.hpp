#pragma once
// The `sim` backend: devices on the in-process simulated plant (software in the loop). They behave
// like their hardware counterparts at the interface — lifecycle, status codes, refusals — and can
// inject the faults the executor must survive.

#include <array>
#include <atomic>
#include <memory>

#include "trady/hal/clock.hpp"
#include "trady/hal/docking_servos.hpp"
#include "trady/hal/esc_bank.hpp"
#include "trady/hal/simulated_plant.hpp"
#include "trady/hal/state_source.hpp"

namespace trady::hal {

/// Raw servo positions of the docking mechanism (hardware-specific: configuration).
struct ServoCalibration {
  int magnet_lock_raw = 5600;  ///< the makers' female lock / unlock
  int magnet_unlock_raw = 11000;
  int pegs_lock_raw = 8800;  ///< the makers' male lock / unlock
  int pegs_unlock_raw = 7000;
  int min_raw = 3500;  ///< KONDO ICS 3.5 range
  int max_raw = 11500;
  /// A servo is at its target within this many raw units.
  int tolerance_raw = 150;
};

/// All eight rotors of the pair, thrust straight into the plant.
class SimEscBank final : public EscBank {
 public:
  SimEscBank(std::shared_ptr<SimulatedPlant> plant, double idle_thrust_n);
  [[nodiscard]] int rotor_count() const noexcept override { return MissionLayout::kRotors; }
  HalStatus write_thrusts(std::span<const double> thrust_n) noexcept override;
  HalStatus write_idle() noexcept override;
  HalStatus write_stop() noexcept override;
  HalStatus on_deactivate() noexcept override { return write_stop(); }
  /// What the bank last sent [N].
  [[nodiscard]] std::array<double, MissionLayout::kRotors> last_thrusts() const noexcept;

 private:
  HalStatus send(const std::array<double, MissionLayout::kRotors>& thrust) noexcept;
  std::shared_ptr<SimulatedPlant> plant_;
  double idle_thrust_n_;
  std::array<std::atomic<double>, MissionLayout::kRotors> last_{};
};

enum class SimServoFault {
  kNone,
  kNoReply,  ///< commands are lost: kTimeout, nothing moves
  kStuck,    ///< commands are acknowledged, the servo does not move
};

/// The magnet and pegs servos: a command moves the servo to its target at once; the plant's lock
/// engages (or opens) over the mechanism time.
class SimDockingServos final : public DockingServos {
 public:
  SimDockingServos(std::shared_ptr<SimulatedPlant> plant, ServoCalibration calibration);
  HalStatus command(DockingServo servo, int position_raw) noexcept override;
  [[nodiscard]] ServoFeedback feedback(DockingServo servo) const noexcept override;
  void set_fault(SimServoFault fault) noexcept;

 private:
  std::shared_ptr<SimulatedPlant> plant_;
  ServoCalibration calibration_;
  std::array<ServoFeedback, kDockingServoCount> feedback_{};
  std::atomic<SimServoFault> fault_{SimServoFault::kNone};
};

enum class SimStateFault {
  kNone,
  kStale,         ///< no new sample arrives (kTimeout; the last one ages)
  kDisconnected,  ///< the link is gone
};

/// A perfect motion-capture link: the plant's true unit states, stamped with the executor's clock.
class SimStateSource final : public StateSource {
 public:
  SimStateSource(std::shared_ptr<SimulatedPlant> plant, const Clock& clock);
  HalStatus read(StateSample& sample) noexcept override;
  void set_fault(SimStateFault fault) noexcept { fault_.store(fault); }

 private:
  std::shared_ptr<SimulatedPlant> plant_;
  const Clock& clock_;
  std::atomic<SimStateFault> fault_{SimStateFault::kNone};
};

}  // namespace trady::hal
