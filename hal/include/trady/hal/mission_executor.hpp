#pragma once
// The real-time executor: runs the TRADY mission automaton on HAL devices with `sampled` guard
// semantics, the same automaton that `trady simulate` integrates and `trady verify` checks.
//
// The discrete semantics is the core's (trady/automata/discrete_semantics.hpp), the same rules the
// simulator applies: the executor only drives it. Each cycle is one instant of the core's tick grid
// (guard samples every guard period, 40 Hz by default, and the automaton's control tick, 200 Hz):
//   read state → [guard sample: the fired edge's actions become servo commands] → the control tick
//   (controllers, thrust transition, allocation, saturation) → urgent edges → write the ESCs →
//   (simulated world: advance the plant) → what no sensor measures (clocks, latches) follows the
//   location's flow to the next instant.
// Software in the loop, the simulated plant carries the FSM's clocks (SimulatedWorld::
// follow_automaton) and reports them with the bodies and rotor thrusts, so that its solver takes
// the simulator's steps: the run is then `trady simulate --semantics sampled` bit for bit.
// A software-in-the-loop run therefore takes the jumps of `trady simulate --semantics sampled` at
// the same instants.
//
// Safety around it: arming (refused without a fresh state estimate or a configured ESC range),
// idle spin before flight, a watchdog on the state's age and the link (controlled descent by
// draining thrust, then disarm), the docking interlock, thrust and servo ranges clamped, and a stop
// request (SIGINT / SIGTERM) → motors idle, disarm, logs flushed. run() never throws: device
// failures are status codes, and every way out of the loop ends disarmed with the docking lock
// left as it is.

#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "trady/automata/discrete_semantics.hpp"
#include "trady/automata/execution_context.hpp"
#include "trady/automata/hybrid_automaton.hpp"
#include "trady/hal/clock.hpp"
#include "trady/hal/device_handle.hpp"
#include "trady/hal/docking_interlock.hpp"
#include "trady/hal/docking_servos.hpp"
#include "trady/hal/esc_bank.hpp"
#include "trady/hal/executor_log.hpp"
#include "trady/hal/sim_devices.hpp"
#include "trady/hal/simulated_world.hpp"
#include "trady/hal/state_source.hpp"
#include "trady/robot/mission.hpp"
#include "trady/specs/spec.hpp"

namespace trady::hal {

/// What a declared action of the automaton does on the robot.
enum class ActionCommand {
  kMagnetLock,    ///< the magnet servo to its lock position
  kMagnetUnlock,  ///< the magnet servo to its unlock position (through the docking interlock)
  kPegsLock,      ///< the pegs servo to its lock position
  kPegsUnlock,    ///< the pegs servo to its unlock position (through the docking interlock)
  kLog,           ///< written to the safety log only (informational actions)
};
const char* to_string(ActionCommand command) noexcept;
/// "magnet_lock", "magnet_unlock", "pegs_lock", "pegs_unlock" or "log"; nullopt otherwise.
std::optional<ActionCommand> action_command(std::string_view name) noexcept;
/// The mission's bindings: magnet_on/pegs_in lock, magnet_off/pegs_out unlock, the controller
/// switches and abort to the log.
std::map<std::string, ActionCommand> default_action_bindings();

struct ExecutorConfig {
  double watchdog_timeout_s = 0.1;  ///< state older than this, or a lost link → descent (> 0)
  double arming_timeout_s = 1.0;    ///< wait this long for a fresh state before refusing to arm
  double idle_spin_s = 1.0;         ///< motors at idle after arming, before the mission starts
  double idle_thrust_n = 0.3;       ///< idle spin per rotor [N] (≥ 0, < the mission's λ_max)
  /// Controlled descent: every rotor's thrust falls at this rate to idle, then disarm [N/s]. The
  /// makers' flight stack drains 0.0025 N per 40 Hz loop: 0.1 N/s.
  double descent_drain_n_per_s = 0.1;
  double servo_timeout_s = 1.0;  ///< a docking servo that has not reached its target by then is faulty
  ServoCalibration servos;
  /// Simulated sensor noise and calibration bias from the mission's scenario (software in the
  /// loop). Off on hardware: the real sensor brings its own.
  bool simulated_sensor_model = true;
  /// Log every n-th control cycle to cycles.csv (≥ 1).
  int log_every_cycles = 1;
  /// Every action the automaton can emit, bound to a command (`hal.actions` in deploy.yaml). An
  /// emitted action without a binding refuses arming; a binding of an action the automaton never
  /// emits is a configuration error.
  std::map<std::string, ActionCommand> actions = default_action_bindings();
  /// Safety specs in past-time STL (H, O, S; no future operator), monitored every control cycle on
  /// the onboard state: the first cycle where one's robustness is negative logs it and starts the
  /// controlled descent (ExecutorOutcome::kSpecViolation). `trady deploy --spec-file FILE`.
  std::vector<std::string> safety_specs;

  /// @throws std::invalid_argument naming the key and its allowed range.
  void validate(const MissionConfig& mission) const;
};

enum class ExecutorOutcome {
  kComplete,        ///< the mission reached a terminal location (see final_location), then landed
  kEndTime,         ///< the mission's end time came first, then landed
  kWatchdog,        ///< stale or lost state, or silent ESCs: controlled descent, disarmed
  kStopped,         ///< a stop request (signal): idle, disarmed
  kArmingRefused,   ///< never armed (see message)
  kDeviceFailure,   ///< a device could not be configured, activated or written
  kAutomatonError,  ///< a reset or control tick failed (idle, disarmed)
  kSpecViolation,   ///< a safety spec's robustness went negative: controlled descent, disarmed
};
const char* to_string(ExecutorOutcome outcome) noexcept;

enum class FlightPhase { kDisarmed, kIdleSpin, kFlight, kDescent };
const char* to_string(FlightPhase phase) noexcept;

struct CycleStatistics {
  long cycles = 0;
  double median_cycle_s = 0.0;  ///< the cycle's work, read to write
  double p99_cycle_s = 0.0;
  double max_cycle_s = 0.0;
  double median_jitter_s = 0.0;  ///< start after the scheduled start
  double p99_jitter_s = 0.0;
  double max_jitter_s = 0.0;
  long deadline_misses = 0;  ///< cycles that ended after the next one was due
};

struct ExecutorReport {
  ExecutorOutcome outcome = ExecutorOutcome::kDeviceFailure;
  std::string message;
  std::vector<EventRecord> events;   ///< the jumps, as the simulator records them; times are mission times
  std::vector<RunWarning> warnings;  ///< what the discrete semantics warned of
  std::vector<std::string> location_names;
  std::string final_location;
  CycleStatistics statistics;
  long refused_releases = 0;
  long esc_write_failures = 0;
  long servo_command_failures = 0;
  long state_timeouts = 0;
  bool disarmed = false;
  /// Mission time of the watchdog's trigger, and of the last fresh state before it (−1: never).
  double watchdog_time_s = -1.0;
  /// For kSpecViolation: the spec, its robustness and the mission time of the cycle that broke it.
  std::string violated_spec;
  double spec_robustness = 0.0;
  double spec_violation_time_s = -1.0;
  double last_fresh_state_s = -1.0;
  /// Mission time at which every rotor was at idle during the descent (−1: no descent).
  double idle_reached_s = -1.0;
  double end_time_s = 0.0;  ///< mission time when the run ended
};

class MissionExecutor {
 public:
  /// @throws std::invalid_argument for a bad mission or executor configuration, or missing devices.
  MissionExecutor(const MissionConfig& mission, ExecutorConfig config, std::unique_ptr<EscBank> escs,
                  std::unique_ptr<DockingServos> servos, std::unique_ptr<StateSource> state, Clock& clock);
  MissionExecutor(const MissionExecutor&) = delete;
  MissionExecutor& operator=(const MissionExecutor&) = delete;

  /// Software/hardware in the loop: the world to step after each cycle, and the stream the
  /// simulated sensor noise draws from (the plant's, so that runs match `trady simulate`).
  void set_world(SimulatedWorld* world, std::mt19937_64* sensor_random) noexcept;
  /// Logs to write (optional; must outlive run()).
  void set_log(ExecutorLog* log) noexcept { log_ = log; }

  // Requests from other threads or signal handlers (lock-free, taken at the next cycle).
  void request_stop() noexcept { stop_.store(true); }
  void request_abort() noexcept { abort_.store(true); }
  /// The operator asks to open the docking lock (goes through the interlock).
  void request_release() noexcept { release_.store(true); }

  /// Runs the whole flight: configure, arm, idle spin, mission, descent or stop, disarm.
  ExecutorReport run() noexcept;

  [[nodiscard]] const HybridAutomaton& automaton() const noexcept { return *automaton_; }
  [[nodiscard]] FlightPhase phase() const noexcept { return phase_.load(); }
  /// The device handles (status queries and tests).
  [[nodiscard]] EscBank* escs() const noexcept { return escs_.get(); }
  [[nodiscard]] DockingServos* servos() const noexcept { return servos_.get(); }

 private:
  struct ServoState {
    int target_raw = 0;
    double since_s = 0.0;
    bool pending = false;
    bool faulty = false;
  };

  bool start_devices(ExecutorReport& report);
  bool arm(ExecutorReport& report);
  bool fill_state(const StateSample& sample);
  /// The jumps recorded since the last call: logged, their actions sent to the servos.
  void handle_fired(ExecutorReport& report);
  /// Advances the onboard state by the location's flow over dt (one explicit Euler step: exact for
  /// what no sensor measures — the clocks ẋ = 1 and the zero-flow latches; the measured components
  /// are overwritten at the next cycle, and a simulated world reports its clocks too).
  void advance_unmeasured(double dt);
  /// Feeds this cycle's sample to every safety monitor; false (report filled) on a violation.
  bool monitor_specs(ExecutorReport& report, std::size_t events_before) noexcept;
  void command_servo(DockingServo servo, bool lock, const std::string& requested_by, ExecutorReport& report);
  void poll_servos(ExecutorReport& report);
  void update_servo_latch();
  bool write_thrusts(const std::array<double, MissionLayout::kRotors>& thrust, ExecutorReport& report);
  void descend(ExecutorReport& report, std::array<double, MissionLayout::kRotors> thrust, double t0, long& k);
  void shutdown(ExecutorReport& report) noexcept;
  void log_cycle(double t, double age, double work, double jitter,
                 const std::array<double, MissionLayout::kRotors>& thrust) noexcept;
  void safety(double t, const std::string& message) noexcept;
  [[nodiscard]] bool docked_location() const;
  [[nodiscard]] const std::string& location_name() const;

  MissionConfig mission_;
  ExecutorConfig config_;
  MissionModels models_;
  std::shared_ptr<const HybridAutomaton> automaton_;
  SimulationOptions semantics_;                 ///< sampled guard semantics at the guard period
  InputTimeline inputs_;                        ///< the scenario's inputs, applied at their instants
  SimulationResult record_;                     ///< events, warnings, counters, written by stepper_
  std::vector<specs::OnlineMonitor> monitors_;  ///< one per config_.safety_specs
  DiscreteStepper stepper_;
  std::size_t handled_events_ = 0;
  StateVector xdot_;  ///< advance_unmeasured's flow buffer
  ExecutionContext onboard_;
  DeviceHandle<EscBank> escs_;
  DeviceHandle<DockingServos> servos_;
  DeviceHandle<StateSource> state_;
  Clock& clock_;
  SimulatedWorld* world_ = nullptr;
  std::mt19937_64* sensor_random_ = nullptr;
  ExecutorLog* log_ = nullptr;
  DockingInterlock interlock_;
  std::array<ServoState, kDockingServoCount> servo_state_{};
  bool servo_fault_reported_ = false;
  StateSample last_sample_;
  bool have_sample_ = false;
  std::array<double, MissionLayout::kRotors> last_thrust_{};
  std::vector<double> cycle_times_;
  std::vector<double> jitters_;
  long cycle_index_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<bool> abort_{false};
  std::atomic<bool> release_{false};
  std::atomic<FlightPhase> phase_{FlightPhase::kDisarmed};
  double now_mission_s_ = 0.0;
  double last_esc_ok_s_ = 0.0;  ///< executor clock of the last acknowledged ESC write
};

}  // namespace trady::hal
