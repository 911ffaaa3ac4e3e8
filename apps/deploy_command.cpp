#include "deploy_command.hpp"

#include "model_files.hpp"

#include <csignal>
#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "mission_outputs.hpp"
#include "run_warnings.hpp"
#include "text_table.hpp"
#include "trady/automata/trace_io.hpp"
#include "trady/hal/clocks.hpp"
#include "trady/hal/deploy_config.hpp"
#include "trady/hal/emulated_world.hpp"
#include "trady/hal/ics_docking_servos.hpp"
#include "trady/hal/mission_executor.hpp"
#include "trady/hal/msp_esc_bank.hpp"
#include "trady/hal/sim_devices.hpp"
#include "trady/hal/split_esc_bank.hpp"
#include "trady/hal/sysfs_pwm_esc_bank.hpp"
#include "trady/hal/udp_state_source.hpp"
#include "trady/scenarios/scenario.hpp"

namespace trady::cli {
namespace {

using namespace trady::hal;

// The executor a signal stops (the handler only stores an atomic flag through it).
std::atomic<MissionExecutor*> g_running{nullptr};

extern "C" void on_stop_signal(int) {
  if (MissionExecutor* e = g_running.load()) e->request_stop();
}

/// Installs SIGINT / SIGTERM handlers for the executor's lifetime, restoring the old ones after.
class StopSignals {
 public:
  explicit StopSignals(MissionExecutor& executor) {
    g_running.store(&executor);
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    g_running.store(nullptr);
  }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

HalBackend backend_named(const std::string& name) {
  if (name == "sim") return HalBackend::kSim;
  if (name == "emulated") return HalBackend::kEmulated;
  if (name == "serial") return HalBackend::kSerial;
  if (name == "pwm") return HalBackend::kPwm;
  throw std::invalid_argument("--hal: expected sim, emulated, serial or pwm, got '" + name + "'");
}

int exit_code(const ExecutorReport& r) {
  switch (r.outcome) {
    case ExecutorOutcome::kComplete:
      return r.final_location == mission_location::kComplete ? 0 : kExitAbort;
    case ExecutorOutcome::kStopped:
      return kExitStopped;
    case ExecutorOutcome::kArmingRefused:
      return kExitArmingRefused;
    default:
      return kExitIncomplete;
  }
}

std::string ms(double seconds) { return format_fixed(seconds * 1e3, 3) + " ms"; }

void print_report(std::ostream& out, const ExecutorReport& r, const DeployConfig& deploy) {
  out << "outcome: " << to_string(r.outcome) << (r.message.empty() ? "" : " — " + r.message) << '\n'
      << "final location: " << r.final_location << (r.disarmed ? ", disarmed" : ", NOT disarmed") << '\n';
  TextTable table({"time [s]", "from", "to", "label", "actions"},
                  {TextTable::Align::kRight, TextTable::Align::kLeft, TextTable::Align::kLeft, TextTable::Align::kLeft,
                   TextTable::Align::kLeft});
  for (const EventRecord& e : r.events) {
    std::string actions;
    for (const std::string& a : e.actions) actions += (actions.empty() ? "" : " ") + a;
    table.add_row({format_fixed(e.time_s, 3), r.location_names[e.from], r.location_names[e.to], e.label, actions});
  }
  table.print(out);
  const CycleStatistics& s = r.statistics;
  out << "cycles: " << s.cycles << " (" << (deploy.realtime ? "real time" : "lock-step, simulated clock")
      << "), work median " << ms(s.median_cycle_s) << ", p99 " << ms(s.p99_cycle_s) << ", max " << ms(s.max_cycle_s)
      << "; start jitter median " << ms(s.median_jitter_s) << ", p99 " << ms(s.p99_jitter_s) << ", max "
      << ms(s.max_jitter_s) << "; deadline misses " << s.deadline_misses << '\n'
      << "faults: " << r.esc_write_failures << " ESC writes failed, " << r.servo_command_failures
      << " servo commands failed, " << r.state_timeouts << " state reads without news, " << r.refused_releases
      << " lock releases refused\n";
}

nlohmann::json report_json(const ExecutorReport& r, const DeployConfig& deploy) {
  nlohmann::json events = nlohmann::json::array();
  for (const EventRecord& e : r.events) {
    events.push_back({{"time_s", e.time_s},
                      {"from", r.location_names[e.from]},
                      {"to", r.location_names[e.to]},
                      {"label", e.label},
                      {"actions", e.actions}});
  }
  const CycleStatistics& s = r.statistics;
  return {{"outcome", to_string(r.outcome)},
          {"message", r.message},
          {"violated_spec", r.violated_spec},
          {"spec_robustness", r.spec_robustness},
          {"spec_violation_time_s", r.spec_violation_time_s},
          {"backend", to_string(deploy.backend)},
          {"realtime", deploy.realtime},
          {"final_location", r.final_location},
          {"disarmed", r.disarmed},
          {"end_time_s", r.end_time_s},
          {"events", events},
          {"warnings", nlohmann::json::parse(warnings_to_json(r.warnings))},
          {"cycles",
           {{"count", s.cycles},
            {"median_work_s", s.median_cycle_s},
            {"p99_work_s", s.p99_cycle_s},
            {"max_work_s", s.max_cycle_s},
            {"median_jitter_s", s.median_jitter_s},
            {"p99_jitter_s", s.p99_jitter_s},
            {"max_jitter_s", s.max_jitter_s},
            {"deadline_misses", s.deadline_misses}}},
          {"faults",
           {{"esc_write_failures", r.esc_write_failures},
            {"servo_command_failures", r.servo_command_failures},
            {"state_timeouts", r.state_timeouts},
            {"refused_releases", r.refused_releases}}},
          {"watchdog_time_s", r.watchdog_time_s},
          {"last_fresh_state_s", r.last_fresh_state_s},
          {"idle_reached_s", r.idle_reached_s}};
}

}  // namespace

CLI::App* add_deploy_command(CLI::App& app, DeployCommandOptions& options) {
  CLI::App* sub = app.add_subcommand(
      "deploy",
      "Run the mission automaton through the HAL: sampled guards at 40 Hz, the control tick, servos and ESCs, "
      "with arming, watchdog, docking interlock; SIGINT/SIGTERM idle the motors and disarm");
  sub->add_option("scenario", options.scenario_path, "Scenario YAML (default: the embedded default scenario)");
  sub->add_option("--hal", options.hal,
                  "Backend: sim (simulated plant in-process), emulated (device emulators on pseudo-terminals in "
                  "front of the plant), serial (ICS servos, MSP flight controllers, UDP state), pwm (sysfs PWM ESCs)")
      ->check(CLI::IsMember({"sim", "emulated", "serial", "pwm"}));
  sub->add_option("--config", options.config_path, "Deployment configuration YAML (see --print-config)");
  sub->add_option("--out", options.output_directory,
                  "Write events.csv, cycles.csv, safety.log, report.json, deploy.yaml and scenario.yaml here");
  sub->add_flag("--realtime", options.realtime,
                "Pace the loop by the steady clock (sim and emulated run lock-step "
                "otherwise; serial and pwm always run in real time)");
  sub->add_flag("--print-config", options.print_config,
                "Print the deployment configuration (defaults or --config) "
                "as YAML and exit");
  sub->add_flag("--quiet", options.quiet, "No progress on stderr");
  sub->add_option("--spec", options.specs,
                  "A safety spec in past-time STL (H, O, S), monitored every cycle; a violation is logged and starts "
                  "the controlled descent (repeatable), e.g. 'H[0, 1] pair.position_m.z > 0.2'")
      ->type_name("FORMULA");
  sub->add_option("--spec-file", options.spec_file, "Safety specs, one per line ('#' starts a comment)")
      ->type_name("FILE");
  sub->add_option_function<std::uint64_t>(
      "--seed", [&options](const std::uint64_t& seed) { options.overrides.seed = seed; },
      "Override the scenario's seed (the simulated plant's noise and gusts)");
  sub->add_option_function<double>(
      "--end-time", [&options](const double& t) { options.overrides.end_time_s = t; },
      "Override the scenario's end time [s]");
  return sub;
}

int run_deploy_command(const DeployCommandOptions& options, std::ostream& out, std::ostream& err) {
  DeployConfig deploy =
      options.config_path.empty() ? DeployConfig::defaults() : load_deploy_config(options.config_path);
  if (!options.hal.empty()) deploy.backend = backend_named(options.hal);
  if (options.realtime) deploy.realtime = true;
  // Real devices run in real time, whatever the file says.
  if (deploy.backend == HalBackend::kSerial || deploy.backend == HalBackend::kPwm) deploy.realtime = true;
  if (options.print_config) {
    out << to_yaml(deploy);
    return 0;
  }
  // The executor evaluates guards at its 40 Hz samples: the scenario runs with sampled semantics.
  ScenarioOverrides overrides = options.overrides;
  overrides.semantics = GuardSemantics::kSampled;
  const MissionConfig mission = load_mission_config(options.scenario_path, overrides);
  // The safety specs are checked before any device or output is touched (past-time, known names).
  std::vector<std::string> specs = options.specs;
  if (!options.spec_file.empty()) {
    for (const auto& [line, text] : read_spec_file(options.spec_file)) specs.push_back(text);
  }
  if (!specs.empty()) {
    const HybridAutomaton automaton = make_mission(mission);
    for (std::size_t k = 0; k < specs.size(); ++k) {
      try {
        (void)specs::OnlineMonitor(specs::Spec::parse(specs[k], automaton));
      } catch (const specs::SpecError& e) {
        throw std::invalid_argument("safety spec " + std::to_string(k + 1) + ": " + e.what());
      }
    }
  }
  deploy.validate(mission);
  const bool hardware = deploy.backend == HalBackend::kSerial || deploy.backend == HalBackend::kPwm;
  deploy.executor.simulated_sensor_model = !hardware;

  // Output files first: a directory that cannot be written is found before anything moves.
  ExecutorLog log;
  if (!options.output_directory.empty()) {
    std::filesystem::create_directories(options.output_directory);
    std::string error;
    if (!log.open(options.output_directory, error)) throw std::runtime_error(error);
    write_file_atomically(options.output_directory + "/deploy.yaml", to_yaml(deploy));
    write_file_atomically(options.output_directory + "/scenario.yaml", to_yaml(mission));
  }

  std::unique_ptr<Clock> clock;
  if (deploy.realtime) {
    clock = std::make_unique<SteadyClock>();
  } else {
    clock = std::make_unique<SimulatedClock>();
  }
  SimulatedWorld* world = nullptr;  // owned by `plant` or `emulated`
  std::shared_ptr<SimulatedPlant> plant;
  std::unique_ptr<EmulatedWorld> emulated;
  std::unique_ptr<EscBank> escs;
  std::unique_ptr<DockingServos> servos;
  std::unique_ptr<StateSource> state;
  std::mt19937_64* sensor_random = nullptr;
  switch (deploy.backend) {
    case HalBackend::kSim:
      plant = std::make_shared<SimulatedPlant>(mission);
      escs = std::make_unique<SimEscBank>(plant, deploy.executor.idle_thrust_n);
      servos = std::make_unique<SimDockingServos>(plant, deploy.executor.servos);
      state = std::make_unique<SimStateSource>(plant, *clock);
      sensor_random = &plant->random();
      world = plant.get();
      break;
    case HalBackend::kEmulated: {
      emulated = std::make_unique<EmulatedWorld>(mission, deploy);
      escs = emulated->make_escs();
      servos = emulated->make_servos();
      state = emulated->make_state_source(*clock);
      sensor_random = &emulated->plant().random();
      world = emulated.get();
      break;
    }
    case HalBackend::kSerial:
    case HalBackend::kPwm: {
      if (deploy.backend == HalBackend::kSerial) {
        std::vector<std::unique_ptr<EscBank>> parts;
        parts.push_back(std::make_unique<MspEscBank>("female_fc", deploy.female_escs));
        parts.push_back(std::make_unique<MspEscBank>("male_fc", deploy.male_escs));
        escs = std::make_unique<SplitEscBank>("escs", std::move(parts));
      } else {
        escs = std::make_unique<SysfsPwmEscBank>("pwm_escs", deploy.pwm);
      }
      servos = std::make_unique<IcsDockingServos>("docking_servos", deploy.servos);
      state = std::make_unique<UdpStateSource>("state", deploy.state, *clock);
      break;
    }
  }
  deploy.executor.safety_specs = specs;
  MissionExecutor executor(mission, deploy.executor, std::move(escs), std::move(servos), std::move(state), *clock);
  executor.set_world(world, sensor_random);
  if (log.is_open()) executor.set_log(&log);
  if (!options.quiet) {
    err << "trady deploy: " << to_string(deploy.backend) << " backend, "
        << (deploy.realtime ? "real time" : "lock-step") << ", scenario '" << mission.name << "' (seed " << mission.seed
        << "); SIGINT/SIGTERM stops (motors idle, disarm)\n";
  }
  ExecutorReport report;
  {
    const StopSignals signals(executor);
    report = executor.run();
  }
  log.close();
  print_report(out, report, deploy);
  print_warnings(err, report.warnings);
  if (!options.output_directory.empty()) {
    write_file_atomically(options.output_directory + "/report.json", report_json(report, deploy).dump(2) + "\n");
    out << "wrote " << options.output_directory << "/{events.csv, cycles.csv, safety.log, report.json, deploy.yaml, "
        << "scenario.yaml}\n";
  }
  return exit_code(report);
}

}  // namespace trady::cli
