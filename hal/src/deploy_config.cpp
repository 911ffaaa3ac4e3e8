#include "trady/hal/deploy_config.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "trady/scenarios/yaml_reader.hpp"

namespace trady::hal {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

class DeployParser : public YamlReader {
 public:
  using YamlReader::YamlReader;

  DeployConfig parse(std::string_view text, const DeployConfig& base) {
    const YamlEntry root = load(text);
    DeployConfig c = base;
    if (root.value.IsDefined() && !root.value.IsNull() && !root.value.IsMap()) {
      fail(root, "expected a map with the key hal, got " + describe(root.value));
    }
    const YamlEntries top = map(root, {"hal"});
    const YamlEntry* hal = find(top, "hal");
    if (!hal) return c;
    const YamlEntries m = map(*hal, {"backend", "realtime", "executor", "servos", "escs", "pwm", "state", "actions",
                                     "emulated_servo_speed_raw_per_s"});
    if (const YamlEntry* e = find(m, "backend")) c.backend = backend(*e);
    read(m, "realtime", c.realtime);
    read(m, "emulated_servo_speed_raw_per_s", c.emulated_servo_speed_raw_per_s);
    if (const YamlEntry* e = find(m, "executor")) executor(*e, c.executor);
    if (const YamlEntry* e = find(m, "servos")) servos(*e, c);
    if (const YamlEntry* e = find(m, "actions")) actions(*e, c.executor.actions);
    if (const YamlEntry* e = find(m, "escs")) escs(*e, c);
    if (const YamlEntry* e = find(m, "pwm")) pwm(*e, c.pwm);
    if (const YamlEntry* e = find(m, "state")) {
      const YamlEntries s = map(*e, {"bind_address", "port"});
      read(s, "bind_address", c.state.bind_address);
      if (const YamlEntry* p = find(s, "port")) c.state.port = integer(*p, 0, 65535);
    }
    return c;
  }

 private:
  HalBackend backend(const YamlEntry& e) const {
    const std::string v = text(e);
    if (v == "sim") return HalBackend::kSim;
    if (v == "emulated") return HalBackend::kEmulated;
    if (v == "serial") return HalBackend::kSerial;
    if (v == "pwm") return HalBackend::kPwm;
    fail(e, "expected sim, emulated, serial or pwm, got '" + v + "'");
  }

  // hal.actions: {action: command, ...} over the defaults; any action name (the executor checks it
  // against the automaton's declarations), a known command.
  void actions(const YamlEntry& e, std::map<std::string, ActionCommand>& bindings) {
    if (!e.value.IsMap()) fail(e, "expected a map of action: command, got " + describe(e.value));
    for (auto it = e.value.begin(); it != e.value.end(); ++it) {
      const YamlEntry key{it->first, it->first.Mark(), e.path};
      const YamlEntry value{it->second, it->second.Mark(), e.path + "." + it->first.as<std::string>("")};
      const std::string action = text(key);
      const std::string command = text(value);
      const auto parsed = action_command(command);
      if (!parsed) {
        fail(value, "expected magnet_lock, magnet_unlock, pegs_lock, pegs_unlock or log, got '" + command + "'");
      }
      bindings[action] = *parsed;
    }
  }

  void executor(const YamlEntry& e, ExecutorConfig& c) {
    const YamlEntries m = map(e, {"watchdog_timeout_s", "arming_timeout_s", "idle_spin_s", "idle_thrust_n",
                                  "descent_drain_n_per_s", "servo_timeout_s", "log_every_cycles"});
    read(m, "watchdog_timeout_s", c.watchdog_timeout_s);
    read(m, "arming_timeout_s", c.arming_timeout_s);
    read(m, "idle_spin_s", c.idle_spin_s);
    read(m, "idle_thrust_n", c.idle_thrust_n);
    read(m, "descent_drain_n_per_s", c.descent_drain_n_per_s);
    read(m, "servo_timeout_s", c.servo_timeout_s);
    if (const YamlEntry* v = find(m, "log_every_cycles")) c.log_every_cycles = integer(*v, 1, 1000000);
  }

  void serial_line(const YamlEntries& m, SerialConfig& port, std::string_view device_key) {
    if (const YamlEntry* v = find(m, device_key)) port.device = text(*v);
    if (const YamlEntry* v = find(m, "baud")) port.baud = integer(*v, 1, 4000000);
  }

  void servos(const YamlEntry& e, DeployConfig& c) {
    const YamlEntries m =
        map(e, {"port", "baud", "magnet_id", "pegs_id", "retries", "reply_timeout_s", "echo", "magnet_lock_raw",
                "magnet_unlock_raw", "pegs_lock_raw", "pegs_unlock_raw", "tolerance_raw"});
    serial_line(m, c.servos.port, "port");
    if (const YamlEntry* v = find(m, "magnet_id")) c.servos.magnet_id = integer(*v, 0, 31);
    if (const YamlEntry* v = find(m, "pegs_id")) c.servos.pegs_id = integer(*v, 0, 31);
    if (const YamlEntry* v = find(m, "retries")) c.servos.retries = integer(*v, 0, 100);
    read(m, "reply_timeout_s", c.servos.reply_timeout_s);
    read(m, "echo", c.servos.echo);
    ServoCalibration& s = c.executor.servos;
    if (const YamlEntry* v = find(m, "magnet_lock_raw")) s.magnet_lock_raw = integer(*v, 3500, 11500);
    if (const YamlEntry* v = find(m, "magnet_unlock_raw")) s.magnet_unlock_raw = integer(*v, 3500, 11500);
    if (const YamlEntry* v = find(m, "pegs_lock_raw")) s.pegs_lock_raw = integer(*v, 3500, 11500);
    if (const YamlEntry* v = find(m, "pegs_unlock_raw")) s.pegs_unlock_raw = integer(*v, 3500, 11500);
    if (const YamlEntry* v = find(m, "tolerance_raw")) s.tolerance_raw = integer(*v, 1, 8000);
  }

  void curve(const YamlEntry& e, ThrustCurve& c) {
    const YamlEntries m = map(e, {"a", "b", "c", "reference_voltage_v", "min_duty_percent", "max_duty_percent"});
    read(m, "a", c.a);
    read(m, "b", c.b);
    read(m, "c", c.c);
    read(m, "reference_voltage_v", c.reference_voltage_v);
    read(m, "min_duty_percent", c.min_duty_percent);
    read(m, "max_duty_percent", c.max_duty_percent);
    const std::string problem = validate_thrust_curve(c);
    if (!problem.empty()) fail(e, problem + " (the ESC's calibrated fit: thrust [N] = a x² + b x + c, x = duty %)");
  }

  void escs(const YamlEntry& e, DeployConfig& c) {
    const YamlEntries m = map(e, {"female_port", "male_port", "baud", "msp_version", "voltage_v", "retries",
                                  "reply_timeout_s", "stop_us", "thrust_curve"});
    for (MspEscBankConfig* b : {&c.female_escs, &c.male_escs}) {
      serial_line(m, b->port, b == &c.female_escs ? "female_port" : "male_port");
      if (const YamlEntry* v = find(m, "msp_version")) b->msp_version = integer(*v, 1, 2);
      read(m, "voltage_v", b->voltage_v);
      if (const YamlEntry* v = find(m, "retries")) b->retries = integer(*v, 0, 100);
      read(m, "reply_timeout_s", b->reply_timeout_s);
      if (const YamlEntry* v = find(m, "stop_us")) b->stop_us = static_cast<std::uint16_t>(integer(*v, 1000, 2000));
      if (const YamlEntry* v = find(m, "thrust_curve")) curve(*v, b->curve);
    }
    c.pwm.curve = c.female_escs.curve;
    c.pwm.voltage_v = c.female_escs.voltage_v;
  }

  void pwm(const YamlEntry& e, SysfsPwmEscBankConfig& c) {
    const YamlEntries m = map(e, {"root", "chip", "channels", "period_us", "stop_us", "min_pulse_us", "max_pulse_us"});
    read(m, "root", c.root);
    if (const YamlEntry* v = find(m, "chip")) c.chip = integer(*v, 0, 1024);
    if (const YamlEntry* v = find(m, "channels")) {
      c.channels.clear();
      for (const YamlEntry& item : list(*v, 8, "channel numbers (female rotors 1–4, then male rotors 1–4)")) {
        c.channels.push_back(integer(item, 0, 1024));
      }
    }
    read(m, "period_us", c.period_us);
    read(m, "stop_us", c.stop_us);
    read(m, "min_pulse_us", c.min_pulse_us);
    read(m, "max_pulse_us", c.max_pulse_us);
  }
};

}  // namespace

const char* to_string(HalBackend backend) noexcept {
  switch (backend) {
    case HalBackend::kSim:
      return "sim";
    case HalBackend::kEmulated:
      return "emulated";
    case HalBackend::kSerial:
      return "serial";
    case HalBackend::kPwm:
      return "pwm";
  }
  return "unknown";
}

DeployConfig DeployConfig::defaults() {
  DeployConfig c;
  c.servos.magnet_id = 0;
  c.servos.pegs_id = 1;
  c.female_escs.motor_count = 4;
  c.male_escs.motor_count = 4;
  c.female_escs.idle_thrust_n = c.executor.idle_thrust_n;
  c.male_escs.idle_thrust_n = c.executor.idle_thrust_n;
  c.pwm.channels = {0, 1, 2, 3, 4, 5, 6, 7};
  c.pwm.idle_thrust_n = c.executor.idle_thrust_n;
  return c;
}

void DeployConfig::validate(const MissionConfig& mission) const {
  executor.validate(mission);
  require(emulated_servo_speed_raw_per_s >= 0.0, "hal.emulated_servo_speed_raw_per_s must be ≥ 0 (0: instant)");
  const bool hardware = backend == HalBackend::kSerial || backend == HalBackend::kPwm;
  require(!(hardware && !realtime), "hal.realtime: the " + std::string(to_string(backend)) +
                                        " backend drives real devices and always runs in real time; set "
                                        "hal.realtime: true");
  if (hardware) {
    require(!servos.port.device.empty(), "hal.servos.port: give the docking servos' serial device, e.g. /dev/ttyUSB0");
    require(servos.magnet_id != servos.pegs_id, "hal.servos.pegs_id must differ from hal.servos.magnet_id");
  }
  if (backend == HalBackend::kSerial) {
    require(
        !female_escs.port.device.empty() && !male_escs.port.device.empty(),
        "hal.escs.female_port and hal.escs.male_port: give each unit's flight controller device, e.g. /dev/ttyACM0");
    require(female_escs.port.device != male_escs.port.device,
            "hal.escs.female_port and hal.escs.male_port must be different devices");
  }
  if (backend == HalBackend::kPwm) {
    require(pwm.channels.size() == 8, "hal.pwm.channels: give 8 channels (female rotors 1–4, then male rotors 1–4)");
  }
}

DeployConfig parse_deploy_config(std::string_view yaml_text, std::string_view source_name, const DeployConfig& base) {
  DeployConfig c = DeployParser(std::string(source_name)).parse(yaml_text, base);
  c.female_escs.idle_thrust_n = c.executor.idle_thrust_n;
  c.male_escs.idle_thrust_n = c.executor.idle_thrust_n;
  c.pwm.idle_thrust_n = c.executor.idle_thrust_n;
  return c;
}

DeployConfig load_deploy_config(const std::filesystem::path& file, const DeployConfig& base) {
  std::ifstream in(file);
  if (!in) {
    throw ScenarioError(file.string(), 0, 0, "",
                        "cannot read the deployment configuration (check the path and its permissions)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_deploy_config(text.str(), file.string(), base);
}

std::string to_yaml(const DeployConfig& c) {
  std::ostringstream o;
  o.precision(10);
  const ExecutorConfig& e = c.executor;
  const ServoCalibration& s = e.servos;
  const ThrustCurve& k = c.female_escs.curve;
  o << "# trady deploy configuration (every key optional; `trady deploy --print-config` prints the defaults)\n"
    << "hal:\n"
    << "  backend: " << to_string(c.backend) << "          # sim | emulated | serial | pwm\n"
    << "  realtime: " << (c.realtime ? "true" : "false") << "       # serial and pwm: always true\n"
    << "  emulated_servo_speed_raw_per_s: " << c.emulated_servo_speed_raw_per_s << "   # 0: instant\n"
    << "  executor:\n"
    << "    watchdog_timeout_s: " << e.watchdog_timeout_s << "\n"
    << "    arming_timeout_s: " << e.arming_timeout_s << "\n"
    << "    idle_spin_s: " << e.idle_spin_s << "\n"
    << "    idle_thrust_n: " << e.idle_thrust_n << "\n"
    << "    descent_drain_n_per_s: " << e.descent_drain_n_per_s << "\n"
    << "    servo_timeout_s: " << e.servo_timeout_s << "\n"
    << "    log_every_cycles: " << e.log_every_cycles << "\n"
    << "  servos:                    # KONDO ICS 3.5, 8E1, half duplex\n"
    << "    port: '" << c.servos.port.device << "'\n"
    << "    baud: " << c.servos.port.baud << "\n"
    << "    magnet_id: " << c.servos.magnet_id << "\n"
    << "    pegs_id: " << c.servos.pegs_id << "\n"
    << "    retries: " << c.servos.retries << "\n"
    << "    reply_timeout_s: " << c.servos.reply_timeout_s << "\n"
    << "    echo: " << (c.servos.echo ? "true" : "false") << "\n"
    << "    magnet_lock_raw: " << s.magnet_lock_raw << "\n"
    << "    magnet_unlock_raw: " << s.magnet_unlock_raw << "\n"
    << "    pegs_lock_raw: " << s.pegs_lock_raw << "\n"
    << "    pegs_unlock_raw: " << s.pegs_unlock_raw << "\n"
    << "    tolerance_raw: " << s.tolerance_raw << "\n"
    << "  escs:                      # one MSP flight controller per unit (MSP_SET_MOTOR)\n"
    << "    female_port: '" << c.female_escs.port.device << "'\n"
    << "    male_port: '" << c.male_escs.port.device << "'\n"
    << "    baud: " << c.female_escs.port.baud << "\n"
    << "    msp_version: " << c.female_escs.msp_version << "\n"
    << "    voltage_v: " << c.female_escs.voltage_v << "\n"
    << "    retries: " << c.female_escs.retries << "\n"
    << "    reply_timeout_s: " << c.female_escs.reply_timeout_s << "\n"
    << "    stop_us: " << c.female_escs.stop_us << "\n"
    << "    thrust_curve: {a: " << k.a << ", b: " << k.b << ", c: " << k.c
    << ", reference_voltage_v: " << k.reference_voltage_v << ", min_duty_percent: " << k.min_duty_percent
    << ", max_duty_percent: " << k.max_duty_percent << "}\n"
    << "  pwm:                       # ESCs on Linux sysfs PWM (backend pwm)\n"
    << "    root: '" << c.pwm.root << "'\n"
    << "    chip: " << c.pwm.chip << "\n"
    << "    channels: [";
  for (std::size_t i = 0; i < c.pwm.channels.size(); ++i) o << (i ? ", " : "") << c.pwm.channels[i];
  o << "]\n"
    << "    period_us: " << c.pwm.period_us << "\n"
    << "    stop_us: " << c.pwm.stop_us << "\n"
    << "    min_pulse_us: " << c.pwm.min_pulse_us << "\n"
    << "    max_pulse_us: " << c.pwm.max_pulse_us << "\n"
    << "  actions:                   # what each action of the FSM commands\n";
  for (const auto& [action, command] : c.executor.actions) o << "    " << action << ": " << to_string(command) << "\n";
  o << "  state:                     # UDP datagrams 'trady_state <female 13> <male 13> [pair 13]'\n"
    << "    bind_address: '" << c.state.bind_address << "'\n"
    << "    port: " << c.state.port << "\n";
  return o.str();
}

}  // namespace trady::hal
