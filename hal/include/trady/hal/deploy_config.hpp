#pragma once
// The deployment configuration (`trady deploy --config FILE`): which backend, the executor's safety
// settings, and the devices' ports, ids, calibration and timeouts. YAML, every key optional (the
// defaults are the makers' hardware where the makers published it), every key checked like a scenario's:
// "file:line:col: hal.servos.magnet_id: …".

#include <filesystem>
#include <string>
#include <string_view>

#include "trady/hal/ics_docking_servos.hpp"
#include "trady/hal/mission_executor.hpp"
#include "trady/hal/msp_esc_bank.hpp"
#include "trady/hal/sysfs_pwm_esc_bank.hpp"
#include "trady/hal/udp_state_source.hpp"
#include "trady/scenarios/scenario.hpp"

namespace trady::hal {

enum class HalBackend {
  kSim,       ///< the simulated plant in-process (software in the loop)
  kEmulated,  ///< device emulators on pseudo-terminals in front of the simulated plant (hardware in the loop)
  kSerial,    ///< ICS servos and MSP flight controllers on serial ports, state over UDP
  kPwm,       ///< ICS servos on a serial port, ESCs on Linux sysfs PWM, state over UDP
};
const char* to_string(HalBackend backend) noexcept;

struct DeployConfig {
  HalBackend backend = HalBackend::kSim;
  /// Pace the loop by the steady clock (always on the robot); otherwise a simulated clock runs the
  /// sim and emulated backends in lock-step, as fast as they compute.
  bool realtime = false;
  ExecutorConfig executor;
  IcsDockingServosConfig servos;
  /// One flight controller per unit (4 rotors each); ports, curve and voltage as configured.
  MspEscBankConfig female_escs;
  MspEscBankConfig male_escs;
  /// The pwm backend: one sysfs bank of 8 channels (female 0–3, male 4–7).
  SysfsPwmEscBankConfig pwm;
  UdpStateSourceConfig state;
  /// Emulated servos' slew rate [raw/s]; 0 = they reach their target at once (lock-step runs, where
  /// the emulator's wall-clock motion would lag the simulated time).
  double emulated_servo_speed_raw_per_s = 0.0;

  static DeployConfig defaults();
  /// Checks what the chosen backend needs (ports given, ids distinct, …) and the executor settings.
  /// @throws std::invalid_argument naming the key.
  void validate(const MissionConfig& mission) const;
};

/// Parses a deployment YAML document (a map under the top-level key `hal`) over `base`.
/// @throws ScenarioError with file, line, column and key for every problem.
DeployConfig parse_deploy_config(std::string_view yaml_text, std::string_view source_name,
                                 const DeployConfig& base = DeployConfig::defaults());
/// @throws ScenarioError for a missing or unreadable file, and as parse_deploy_config().
DeployConfig load_deploy_config(const std::filesystem::path& file, const DeployConfig& base = DeployConfig::defaults());
/// The configuration as YAML that parse_deploy_config() reads back (`trady deploy --print-config`).
std::string to_yaml(const DeployConfig& config);

}  // namespace trady::hal
