#include "trady/hal/mission_executor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include "trady/automata/text_format.hpp"
#include "trady/dynamics/rigid_coupling.hpp"

namespace trady::hal {
namespace {

using L = MissionLayout;

std::string format_s(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", v);
  return buffer;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("executor configuration: " + message);
}

}  // namespace

const char* to_string(ExecutorOutcome outcome) noexcept {
  switch (outcome) {
    case ExecutorOutcome::kComplete:
      return "complete";
    case ExecutorOutcome::kEndTime:
      return "end_time";
    case ExecutorOutcome::kWatchdog:
      return "watchdog";
    case ExecutorOutcome::kSpecViolation:
      return "spec_violation";
    case ExecutorOutcome::kStopped:
      return "stopped";
    case ExecutorOutcome::kArmingRefused:
      return "arming_refused";
    case ExecutorOutcome::kDeviceFailure:
      return "device_failure";
    case ExecutorOutcome::kAutomatonError:
      return "automaton_error";
  }
  return "unknown";
}

const char* to_string(FlightPhase phase) noexcept {
  switch (phase) {
    case FlightPhase::kDisarmed:
      return "disarmed";
    case FlightPhase::kIdleSpin:
      return "idle_spin";
    case FlightPhase::kFlight:
      return "flight";
    case FlightPhase::kDescent:
      return "descent";
  }
  return "unknown";
}

void ExecutorConfig::validate(const MissionConfig& mission) const {
  require(watchdog_timeout_s > 0.0, "hal.watchdog_timeout_s must be > 0 (default 0.1 s)");
  require(watchdog_timeout_s >= mission.controllers.control_period_s,
          "hal.watchdog_timeout_s must be at least one control period (" +
              format_s(mission.controllers.control_period_s) + " s)");
  require(arming_timeout_s > 0.0, "hal.arming_timeout_s must be > 0");
  require(idle_spin_s >= 0.0, "hal.idle_spin_s must be ≥ 0");
  require(idle_thrust_n >= 0.0 && idle_thrust_n < mission.max_thrust_n,
          "hal.idle_thrust_n must be in [0, max_thrust_n = " + format_s(mission.max_thrust_n) + " N)");
  require(descent_drain_n_per_s > 0.0, "hal.descent_drain_n_per_s must be > 0 (the makers drain 0.1 N/s)");
  require(servo_timeout_s > 0.0, "hal.servo_timeout_s must be > 0");
  require(log_every_cycles >= 1, "hal.log_every_cycles must be ≥ 1");
  const ServoCalibration& s = servos;
  require(s.min_raw < s.max_raw, "hal.servos.min_raw must be below max_raw");
  for (int raw : {s.magnet_lock_raw, s.magnet_unlock_raw, s.pegs_lock_raw, s.pegs_unlock_raw}) {
    require(raw >= s.min_raw && raw <= s.max_raw, "servo position " + std::to_string(raw) + " outside [" +
                                                      std::to_string(s.min_raw) + ", " + std::to_string(s.max_raw) +
                                                      "] (hal.servos.*_raw)");
  }
  require(s.tolerance_raw > 0, "hal.servos.tolerance_raw must be > 0");
  require(std::abs(s.magnet_lock_raw - s.magnet_unlock_raw) > s.tolerance_raw &&
              std::abs(s.pegs_lock_raw - s.pegs_unlock_raw) > s.tolerance_raw,
          "lock and unlock positions must differ by more than hal.servos.tolerance_raw");
}

namespace {
constexpr std::pair<ActionCommand, const char*> kActionCommands[] = {
    {ActionCommand::kMagnetLock, "magnet_lock"},
    {ActionCommand::kMagnetUnlock, "magnet_unlock"},
    {ActionCommand::kPegsLock, "pegs_lock"},
    {ActionCommand::kPegsUnlock, "pegs_unlock"},
    {ActionCommand::kLog, "log"},
};

SimulationOptions onboard_semantics(const MissionConfig& mission) {
  SimulationOptions o = mission_simulation_options(mission);
  o.guard_semantics = GuardSemantics::kSampled;  // guards are sampled on hardware
  return o;
}

MissionConfig onboard_mission(MissionConfig mission, const ExecutorConfig& config) {
  if (!config.simulated_sensor_model) {
    // On the robot the state comes from the real sensors, with their own noise and calibration.
    mission.disturbances.noise.enabled = false;
    mission.female.position_bias_m.setZero();
    mission.male.position_bias_m.setZero();
  }
  return mission;
}
}  // namespace

const char* to_string(ActionCommand command) noexcept {
  for (const auto& [c, name] : kActionCommands) {
    if (c == command) return name;
  }
  return "unknown";
}

std::optional<ActionCommand> action_command(std::string_view name) noexcept {
  for (const auto& [c, n] : kActionCommands) {
    if (name == n) return c;
  }
  return std::nullopt;
}

std::map<std::string, ActionCommand> default_action_bindings() {
  return {{"magnet_on", ActionCommand::kMagnetLock},
          {"pegs_in", ActionCommand::kPegsLock},
          {"magnet_off", ActionCommand::kMagnetUnlock},
          {"pegs_out", ActionCommand::kPegsUnlock},
          {"switch_to_assembled", ActionCommand::kLog},
          {"switch_to_unit", ActionCommand::kLog},
          {"abort", ActionCommand::kLog}};
}

MissionExecutor::MissionExecutor(const MissionConfig& mission, ExecutorConfig config, std::unique_ptr<EscBank> escs,
                                 std::unique_ptr<DockingServos> servos, std::unique_ptr<StateSource> state,
                                 Clock& clock)
    : mission_(onboard_mission(mission, config)),
      config_(config),
      models_(MissionModels::from(mission_)),
      automaton_(std::make_shared<const HybridAutomaton>(make_mission(mission_))),
      semantics_(onboard_semantics(mission_)),
      inputs_(mission_input_timeline(mission_)),
      stepper_(*automaton_, semantics_, record_, /*record_jump_samples=*/false),
      onboard_(ExecutionContext::initial(*automaton_, mission_.seed)),
      escs_(std::move(escs)),
      servos_(std::move(servos)),
      state_(std::move(state)),
      clock_(clock) {
  config_.validate(mission_);
  if (!escs_.has_device() || !servos_.has_device() || !state_.has_device()) {
    throw std::invalid_argument("MissionExecutor: an ESC bank, docking servos and a state source are required");
  }
  for (const auto& [action, command] : config_.actions) {
    if (automaton_->declarations().action_index(action) < 0) {
      std::string declared;
      for (const ActionSpec& a : automaton_->declarations().actions)
        declared += (declared.empty() ? "" : ", ") + a.name;
      throw std::invalid_argument("executor configuration: hal.actions." + action +
                                  ": the mission declares no such action (it declares: " + declared + ")");
    }
  }
  if (escs_.get()->rotor_count() != L::kRotors) {
    throw std::invalid_argument("MissionExecutor: the ESC bank drives " + std::to_string(escs_.get()->rotor_count()) +
                                " rotors; the TRADY pair has " + std::to_string(L::kRotors));
  }
  for (int i = 0; i < L::kRotors; ++i) last_thrust_[static_cast<std::size_t>(i)] = onboard_.discrete[L::kCommands + i];
  servo_state_[static_cast<std::size_t>(DockingServo::kMagnet)].target_raw = config_.servos.magnet_unlock_raw;
  servo_state_[static_cast<std::size_t>(DockingServo::kPegs)].target_raw = config_.servos.pegs_unlock_raw;
  // Bad specs fail here, before anything is armed (SpecError: the column and what was expected).
  for (const std::string& text : config_.safety_specs) {
    monitors_.emplace_back(specs::Spec::parse(text, *automaton_));
  }
}

void MissionExecutor::set_world(SimulatedWorld* world, std::mt19937_64* sensor_random) noexcept {
  world_ = world;
  sensor_random_ = sensor_random;
}

const std::string& MissionExecutor::location_name() const { return automaton_->location(onboard_.location).name; }

bool MissionExecutor::docked_location() const { return onboard_.state.size() == L::kDockedSize; }

void MissionExecutor::safety(double t, const std::string& message) noexcept {
  if (log_) log_->safety(t, message);
}

bool MissionExecutor::start_devices(ExecutorReport& report) {
  auto check = [&](const char* what, HalStatus status, const Device* device) {
    if (status == HalStatus::kOk) return true;
    report.outcome = ExecutorOutcome::kDeviceFailure;
    report.message = std::string(what) + " failed (" + to_string(status) + ")" +
                     (device && !device->last_error().empty() ? ": " + device->last_error() : std::string());
    safety(clock_.now_s(), report.message);
    return false;
  };
  return check("configuring the ESC bank", escs_.configure(), escs_.get()) &&
         check("configuring the docking servos", servos_.configure(), servos_.get()) &&
         check("configuring the state source", state_.configure(), state_.get()) &&
         check("activating the state source", state_.activate(), state_.get()) &&
         check("activating the docking servos", servos_.activate(), servos_.get());
}

bool MissionExecutor::arm(ExecutorReport& report) {
  const double dt = mission_.controllers.control_period_s;
  auto refuse = [&](const std::string& why) {
    report.outcome = ExecutorOutcome::kArmingRefused;
    report.message = "arming refused: " + why;
    safety(clock_.now_s(), report.message);
    return false;
  };
  for (const ActionSpec& a : automaton_->declarations().actions) {
    if (!config_.actions.count(a.name)) {
      return refuse("action '" + a.name + "' (" + a.description +
                    ") has no binding; bind it under hal.actions in the deploy configuration (magnet_lock, "
                    "magnet_unlock, pegs_lock, pegs_unlock or log)");
    }
  }
  if (!escs_.get()->range_configured()) {
    return refuse("the ESC bank has no configured command range (set its min/max pulse and thrust curve)");
  }
  // A fresh state estimate: one sample no older than the watchdog limit.
  const double give_up = clock_.now_s() + config_.arming_timeout_s;
  for (;;) {
    if (stop_.load()) {
      report.outcome = ExecutorOutcome::kStopped;
      report.message = "stopped before arming";
      return false;
    }
    StateSample sample;
    const HalStatus s = state_.read([&](StateSource& src) { return src.read(sample); });
    if (s == HalStatus::kOk && clock_.now_s() - sample.stamp_s <= config_.watchdog_timeout_s) {
      last_sample_ = sample;
      have_sample_ = true;
      break;
    }
    if (clock_.now_s() >= give_up) {
      return refuse("no fresh state estimate within " + format_s(config_.arming_timeout_s) +
                    " s (last read: " + to_string(s) + ")");
    }
    clock_.sleep_until(clock_.now_s() + dt);
  }
  const HalStatus a = escs_.activate();
  if (a != HalStatus::kOk) {
    report.outcome = ExecutorOutcome::kDeviceFailure;
    report.message = std::string("activating the ESC bank failed (") + to_string(a) + "): " + escs_.get()->last_error();
    safety(clock_.now_s(), report.message);
    return false;
  }
  safety(clock_.now_s(), "armed: fresh state estimate, ESC range configured");
  // Idle spin: every motor at idle for a while, the state still fresh.
  phase_.store(FlightPhase::kIdleSpin);
  const double start = clock_.now_s();
  const long cycles = std::lround(config_.idle_spin_s / dt);
  for (long k = 0; k < cycles; ++k) {
    if (stop_.load()) {
      report.outcome = ExecutorOutcome::kStopped;
      report.message = "stopped during the idle spin";
      safety(clock_.now_s(), report.message);
      return false;
    }
    (void)escs_.write([](EscBank& e) { return e.write_idle(); });
    StateSample sample;
    if (state_.read([&](StateSource& src) { return src.read(sample); }) == HalStatus::kOk) last_sample_ = sample;
    if (clock_.now_s() - last_sample_.stamp_s > config_.watchdog_timeout_s) {
      return refuse("the state estimate went stale during the idle spin");
    }
    clock_.sleep_until(start + static_cast<double>(k + 1) * dt);
  }
  safety(clock_.now_s(), "idle spin done (" + format_s(config_.idle_spin_s) + " s at " +
                             format_s(config_.idle_thrust_n) + " N per rotor); mission starts");
  return true;
}

bool MissionExecutor::fill_state(const StateSample& sample) {
  StateVector& x = onboard_.state;
  if (docked_location()) {
    x.segment<RigidBodyState::kSize>(L::kPair) =
        sample.has_pair ? sample.pair : body_state_from_part(sample.female, models_.female_in_pair);
  } else {
    x.segment<RigidBodyState::kSize>(L::kFemale) = sample.female;
    x.segment<RigidBodyState::kSize>(L::kMale) = sample.male;
  }
  const auto& thrusts = sample.has_rotor_thrusts ? sample.rotor_thrust_n : last_thrust_;
  const int first = docked_location() ? L::kDockedThrusts : L::kSeparateThrusts;
  for (int i = 0; i < L::kRotors; ++i) x[first + i] = thrusts[static_cast<std::size_t>(i)];
  if (sample.has_clocks && sample.has_pair == docked_location()) {
    x[docked_location() ? L::kDockedClock : L::kSeparateClock] = sample.location_clock_s;
    x[docked_location() ? L::kDockedAssemblyClock : L::kSeparateAssemblyClock] = sample.assembly_clock_s;
  }
  return x.allFinite();
}

void MissionExecutor::command_servo(DockingServo servo, bool lock, const std::string& requested_by,
                                    ExecutorReport& report) {
  if (!lock) {
    const InterlockDecision d =
        interlock_.request_release(location_name(), docked_location(), now_mission_s_, requested_by);
    if (!d.allowed) {
      ++report.refused_releases;
      safety(now_mission_s_, interlock_.refusals().back());
      return;
    }
  }
  const ServoCalibration& c = config_.servos;
  int raw = servo == DockingServo::kMagnet ? (lock ? c.magnet_lock_raw : c.magnet_unlock_raw)
                                           : (lock ? c.pegs_lock_raw : c.pegs_unlock_raw);
  raw = std::clamp(raw, c.min_raw, c.max_raw);
  ServoState& st = servo_state_[static_cast<std::size_t>(servo)];
  st.target_raw = raw;
  st.since_s = now_mission_s_;
  st.pending = true;
  st.faulty = false;
  const HalStatus s = servos_.write([&](DockingServos& d) { return d.command(servo, raw); });
  const ServoFeedback f = servos_.get()->feedback(servo);
  if (s == HalStatus::kOk && f.replied && std::abs(f.position_raw - raw) <= c.tolerance_raw) st.pending = false;
  update_servo_latch();
  if (s != HalStatus::kOk) {
    ++report.servo_command_failures;
    safety(now_mission_s_, std::string(to_string(servo)) + " servo command " + std::to_string(raw) + " failed (" +
                               to_string(s) + "); retrying at the next guard sample");
  }
}

void MissionExecutor::poll_servos(ExecutorReport& report) {
  for (int i = 0; i < kDockingServoCount; ++i) {
    const auto servo = static_cast<DockingServo>(i);
    ServoState& st = servo_state_[static_cast<std::size_t>(i)];
    if (st.pending) {
      const ServoFeedback f = servos_.get()->feedback(servo);
      if (f.replied && std::abs(f.position_raw - st.target_raw) <= config_.servos.tolerance_raw) {
        st.pending = false;
      } else if (now_mission_s_ - st.since_s > config_.servo_timeout_s) {
        st.pending = false;
        st.faulty = true;
        safety(now_mission_s_, std::string(to_string(servo)) + " servo did not reach " + std::to_string(st.target_raw) +
                                   " within " + format_s(config_.servo_timeout_s) + " s (last reply: " +
                                   (f.replied ? std::to_string(f.position_raw) : "none") + "): docking servo fault");
      } else {
        const HalStatus s = servos_.write([&](DockingServos& d) { return d.command(servo, st.target_raw); });
        if (s != HalStatus::kOk) ++report.servo_command_failures;
      }
    }
  }
  update_servo_latch();
}

void MissionExecutor::update_servo_latch() {
  // The FSM's "docking servos working" guard reads this: capture and release wait until both servos
  // have reached their commanded positions, and never come after a servo fault.
  bool busy = false;
  for (const ServoState& st : servo_state_) busy = busy || st.pending || st.faulty;
  MissionInputs& inputs = mission_inputs(onboard_);
  if (busy) inputs.servo_fault = true;
  if (!busy && servo_fault_reported_) inputs.servo_fault = false;
  servo_fault_reported_ = busy;
}

void MissionExecutor::handle_fired(ExecutorReport& report) {
  for (; handled_events_ < record_.events.size(); ++handled_events_) {
    const EventRecord& e = record_.events[handled_events_];
    if (log_) log_->event(*automaton_, e);
    for (const std::string& a : e.actions) {
      const auto binding = config_.actions.find(a);
      if (binding == config_.actions.end()) continue;  // arming checked every declared action
      const ActionCommand command = binding->second;
      if (command == ActionCommand::kLog) {
        safety(now_mission_s_, "action " + a + " (" + e.label + ")");
        continue;
      }
      const bool magnet = command == ActionCommand::kMagnetLock || command == ActionCommand::kMagnetUnlock;
      const bool lock = command == ActionCommand::kMagnetLock || command == ActionCommand::kPegsLock;
      command_servo(magnet ? DockingServo::kMagnet : DockingServo::kPegs, lock, e.label, report);
    }
  }
}

bool MissionExecutor::monitor_specs(ExecutorReport& report, std::size_t events_before) noexcept {
  // One sample per cycle: the onboard state after the cycle's instant, tagged with the last jump
  // the instant took (so event(label) sees it).
  specs::SpecSample sample{now_mission_s_, onboard_.location, &onboard_.state, &onboard_.discrete, -1};
  if (record_.events.size() > events_before) sample.edge = static_cast<int>(record_.events.back().edge);
  try {
    for (std::size_t k = 0; k < monitors_.size(); ++k) {
      const double rho = monitors_[k].update(sample);
      if (rho < 0.0) {
        report.outcome = ExecutorOutcome::kSpecViolation;
        report.violated_spec = config_.safety_specs[k];
        report.spec_robustness = rho;
        report.spec_violation_time_s = now_mission_s_;
        report.message = "safety spec '" + config_.safety_specs[k] + "' violated in " + location_name() +
                         " (robustness " + format_number(rho) + ")";
        return false;
      }
    }
  } catch (const std::exception& e) {  // only std::bad_alloc can come from a monitor
    report.outcome = ExecutorOutcome::kSpecViolation;
    report.message = std::string("safety spec monitoring failed: ") + e.what();
    return false;
  }
  return true;
}

void MissionExecutor::advance_unmeasured(double dt) {
  const Location& loc = automaton_->location(onboard_.location);
  xdot_.resize(onboard_.state.size());  // allocates only when the dimension changes
  loc.flow(onboard_.time_s, onboard_.state, onboard_.discrete, xdot_);
  onboard_.state += dt * xdot_;
}

bool MissionExecutor::write_thrusts(const std::array<double, L::kRotors>& thrust, ExecutorReport& report) {
  std::array<double, L::kRotors> clamped{};
  for (std::size_t i = 0; i < clamped.size(); ++i) {
    clamped[i] = std::isfinite(thrust[i]) ? std::clamp(thrust[i], 0.0, mission_.max_thrust_n) : 0.0;
  }
  const HalStatus s = escs_.write([&](EscBank& e) { return e.write_thrusts(clamped); });
  last_thrust_ = clamped;  // what the ESCs were asked for, acknowledged or not
  if (s == HalStatus::kOk) {
    last_esc_ok_s_ = clock_.now_s();
    return true;
  }
  ++report.esc_write_failures;
  if (report.esc_write_failures == 1 || report.esc_write_failures % 100 == 0) {
    safety(now_mission_s_, std::string("ESC write failed (") + to_string(s) + "), " +
                               std::to_string(report.esc_write_failures) + " so far: " + escs_.get()->last_error());
  }
  return s != HalStatus::kDisconnected;
}

void MissionExecutor::log_cycle(double t, double age, double work, double jitter,
                                const std::array<double, L::kRotors>& thrust) noexcept {
  if (!log_ || cycle_index_ % config_.log_every_cycles != 0) return;
  CycleLogLine line;
  line.time_s = t;
  line.phase = to_string(phase_.load());
  line.location = location_name().c_str();
  line.state_age_s = age;
  line.cycle_s = work;
  line.jitter_s = jitter;
  for (std::size_t i = 0; i < thrust.size(); ++i) line.thrust_n[i] = thrust[i];
  line.magnet_target_raw = servo_state_[0].target_raw;
  line.pegs_target_raw = servo_state_[1].target_raw;
  log_->cycle(line);
}

void MissionExecutor::descend(ExecutorReport& report, std::array<double, L::kRotors> thrust, double t0, long& k) {
  // Controlled descent: drain every rotor's thrust to idle, then disarm (in shutdown).
  phase_.store(FlightPhase::kDescent);
  const double dt = mission_.controllers.control_period_s;
  const double step = config_.descent_drain_n_per_s * dt;
  for (;; ++k) {
    if (stop_.load()) {
      safety(now_mission_s_, "stop requested during the descent: motors to idle, disarming");
      return;
    }
    now_mission_s_ = static_cast<double>(k) * dt;
    bool at_idle = true;
    for (double& t : thrust) {
      t = std::max(config_.idle_thrust_n, t - step);
      at_idle = at_idle && t <= config_.idle_thrust_n;
    }
    if (!write_thrusts(thrust, report)) return;
    StateSample sample;
    if (state_.read([&](StateSource& src) { return src.read(sample); }) == HalStatus::kOk) last_sample_ = sample;
    log_cycle(now_mission_s_, clock_.now_s() - last_sample_.stamp_s, 0.0, 0.0, thrust);
    ++cycle_index_;
    if (world_) {
      std::string error;
      if (!world_->advance_to(static_cast<double>(k + 1) * dt, error)) {
        safety(now_mission_s_, "simulated world: " + error);
        return;
      }
    }
    if (at_idle) {
      report.idle_reached_s = now_mission_s_;
      safety(now_mission_s_, "descent: every rotor at idle (" + format_s(config_.idle_thrust_n) + " N)");
      ++k;
      return;
    }
    clock_.sleep_until(t0 + static_cast<double>(k + 1) * dt);
  }
}

void MissionExecutor::shutdown(ExecutorReport& report) noexcept {
  (void)escs_.write([](EscBank& e) { return e.write_idle(); });
  (void)escs_.write([](EscBank& e) { return e.write_stop(); });
  (void)escs_.deactivate();
  (void)servos_.deactivate();  // servos hold: the docking lock stays as it is
  (void)state_.deactivate();
  phase_.store(FlightPhase::kDisarmed);
  report.disarmed = true;
  report.refused_releases = interlock_.refused();
  try {
    report.events = record_.events;
    report.warnings = record_.warnings;
    report.final_location = location_name();
    report.statistics.cycles = static_cast<long>(cycle_times_.size());
    report.statistics.median_cycle_s = quantile(cycle_times_, 0.5);
    report.statistics.p99_cycle_s = quantile(cycle_times_, 0.99);
    report.statistics.max_cycle_s = quantile(cycle_times_, 1.0);
    report.statistics.median_jitter_s = quantile(jitters_, 0.5);
    report.statistics.p99_jitter_s = quantile(jitters_, 0.99);
    report.statistics.max_jitter_s = quantile(jitters_, 1.0);
  } catch (...) {  // out of memory: the statistics stay empty
  }
  report.end_time_s = now_mission_s_;
  safety(now_mission_s_, std::string("disarmed: motors stopped, docking lock ") +
                             (docked_location() ? "engaged" : "as it was") + "; outcome " + to_string(report.outcome) +
                             (report.message.empty() ? "" : ": " + report.message));
  if (log_) log_->flush();
}

ExecutorReport MissionExecutor::run() noexcept {
  ExecutorReport report;
  try {
    for (std::size_t i = 0; i < automaton_->location_count(); ++i) {
      report.location_names.push_back(automaton_->location(i).name);
    }
    if (!start_devices(report) || !arm(report)) {
      shutdown(report);
      return report;
    }
    phase_.store(FlightPhase::kFlight);
    last_esc_ok_s_ = clock_.now_s();
    const double dt = mission_.controllers.control_period_s;
    // The instants of the core's tick grid: guard samples and the control tick (the plant's own
    // time events run in the simulated world, not here).
    TickGrid grid(*automaton_, semantics_, 0.0, {kMissionControlEvent});
    grid.add_inputs(inputs_);
    const double t0 = clock_.now_s();
    cycle_times_.reserve(static_cast<std::size_t>(mission_.end_time_s / dt) + 16);
    jitters_.reserve(cycle_times_.capacity());
    long terminal_cycles = -1;
    bool descend_after = false;
    long k = 0;
    DueAtInstant due;  // reused at every cycle
    for (;; ++k) {
      grid.take(due);
      now_mission_s_ = due.time_s;
      const double scheduled = t0 + now_mission_s_;
      const double wake = clock_.now_s();
      if (stop_.load()) {
        report.outcome = ExecutorOutcome::kStopped;
        report.message = "stop requested in " + location_name() + ": motors to idle, disarming";
        safety(now_mission_s_, report.message);
        break;
      }
      // Read the state; the watchdog.
      StateSample sample;
      const HalStatus read = state_.read([&](StateSource& src) { return src.read(sample); });
      if (read == HalStatus::kOk) {
        last_sample_ = sample;
        report.last_fresh_state_s = now_mission_s_;
      } else {
        ++report.state_timeouts;
      }
      const double age = wake - last_sample_.stamp_s;
      if (read == HalStatus::kDisconnected || age > config_.watchdog_timeout_s) {
        report.outcome = ExecutorOutcome::kWatchdog;
        report.watchdog_time_s = now_mission_s_;
        report.message = read == HalStatus::kDisconnected ? "watchdog: the state link is lost"
                                                          : "watchdog: state " + format_s(age) + " s old > " +
                                                                format_s(config_.watchdog_timeout_s) + " s";
        safety(now_mission_s_, report.message + " in " + location_name() + ": controlled descent");
        descend_after = true;
        break;
      }
      onboard_.time_s = now_mission_s_;
      if (!fill_state(last_sample_)) {
        report.outcome = ExecutorOutcome::kAutomatonError;
        report.message = "the state estimate is not finite";
        safety(now_mission_s_, report.message);
        break;
      }
      // Operator requests.
      if (abort_.exchange(false)) {
        mission_inputs(onboard_).abort = true;
        safety(now_mission_s_, "operator abort requested in " + location_name());
      }
      if (release_.exchange(false)) {
        command_servo(DockingServo::kMagnet, false, "operator", report);
        command_servo(DockingServo::kPegs, false, "operator", report);
      }
      // The instant, as the core defines it: the first one settles, then the guard sample (its
      // edge's actions become servo commands), then the control tick and the urgent edges it enabled.
      const std::size_t events_before = record_.events.size();
      StepOutcome step = k == 0 ? stepper_.begin(onboard_) : StepOutcome{};
      if (step.ok() && due.sample) {
        poll_servos(report);
        step = stepper_.sample(onboard_);
      }
      handle_fired(report);
      if (step.ok()) step = stepper_.time_events(onboard_, due, sensor_random_);
      handle_fired(report);
      if (!step.ok()) {
        report.outcome = ExecutorOutcome::kAutomatonError;
        report.message = step.stop->message;
        safety(now_mission_s_, report.message);
        break;
      }
      if (!monitors_.empty() && !monitor_specs(report, events_before)) {
        safety(now_mission_s_, report.message + ": controlled descent");
        descend_after = true;
        break;
      }
      std::array<double, L::kRotors> thrust{};
      for (int i = 0; i < L::kRotors; ++i) thrust[static_cast<std::size_t>(i)] = onboard_.discrete[L::kCommands + i];
      if (!write_thrusts(thrust, report)) {
        report.outcome = ExecutorOutcome::kDeviceFailure;
        report.message = "the ESC link is lost: " + escs_.get()->last_error();
        safety(now_mission_s_, report.message);
        break;
      }
      if (clock_.now_s() - last_esc_ok_s_ > config_.watchdog_timeout_s) {
        // The flight controllers stopped acknowledging: keep sending a draining thrust (the link
        // may still carry commands one way), then disarm.
        report.outcome = ExecutorOutcome::kWatchdog;
        report.watchdog_time_s = now_mission_s_;
        report.message = "watchdog: the ESCs have not acknowledged for " + format_s(clock_.now_s() - last_esc_ok_s_) +
                         " s > " + format_s(config_.watchdog_timeout_s) + " s (" + escs_.get()->last_error() + ")";
        safety(now_mission_s_, report.message + " in " + location_name() + ": controlled descent");
        descend_after = true;
        break;
      }
      const double work = clock_.now_s() - wake;
      cycle_times_.push_back(work);
      jitters_.push_back(wake - scheduled);
      if (wake + work > scheduled + dt) ++report.statistics.deadline_misses;
      log_cycle(now_mission_s_, age, work, wake - scheduled, last_thrust_);
      ++cycle_index_;
      // The simulated world moves on under these commands, to the next instant of the grid (counted,
      // never summed, so it stays on the simulator's tick grid).
      const double next = grid.next();
      std::string error;
      if (world_) world_->follow_automaton(onboard_);
      if (world_ && !world_->advance_to(next, error)) {
        report.outcome = ExecutorOutcome::kDeviceFailure;
        report.message = "simulated world: " + error;
        safety(now_mission_s_, report.message);
        break;
      }
      advance_unmeasured(next - now_mission_s_);
      // The end: a terminal location held for the dwell, or the end time; then land.
      if (automaton_->location(onboard_.location).terminal && terminal_cycles < 0) {
        terminal_cycles = std::lround(mission_.terminal_dwell_s / dt);
      }
      if (terminal_cycles >= 0 && terminal_cycles-- == 0) {
        report.outcome = ExecutorOutcome::kComplete;
        report.message = "mission ended in " + location_name();
        safety(now_mission_s_ + dt, report.message + ": controlled descent");
        descend_after = true;
        break;
      }
      if (next >= mission_.end_time_s - 1e-9) {
        report.outcome = ExecutorOutcome::kEndTime;
        report.message = "end time " + format_s(mission_.end_time_s) + " s reached in " + location_name();
        safety(next, report.message + ": controlled descent");
        descend_after = true;
        break;
      }
      clock_.sleep_until(t0 + next);
    }
    if (descend_after) {
      k = std::lround(grid.next() / dt);  // the descent's cycles go on from the next instant
      descend(report, last_thrust_, t0, k);
    }
  } catch (const std::exception& e) {
    report.outcome = ExecutorOutcome::kAutomatonError;
    report.message = std::string("unexpected error: ") + e.what();
    safety(now_mission_s_, report.message);
  } catch (...) {
    report.outcome = ExecutorOutcome::kAutomatonError;
    report.message = "unexpected error";
    safety(now_mission_s_, report.message);
  }
  shutdown(report);
  return report;
}

}  // namespace trady::hal
