#pragma once
// Closed-loop flight experiments of the paper (sec. Experiment): hover, the circle and yaw torque,
// for a single unit (female or male) and for the assembled pair.

#include <cstdint>
#include <string>

#include "trady/automata/simulation_options.hpp"
#include "trady/automata/trace.hpp"
#include "trady/dynamics/assembly.hpp"
#include "trady/robot/flight_loop.hpp"

namespace trady {

/// Which body flies.
enum class FlightBody { kFemaleUnit, kMaleUnit, kAssembled };
std::string_view to_string(FlightBody body);

/// The plant's deviation from the controllers' model (documented model error): true mass and
/// inertia scale, and rotor efficiencies of each unit. Defaults: a few per cent, different per unit,
/// so that the integral terms have something to compensate (sec. System Switching).
struct ModelError {
  double female_mass_scale = 1.03;
  double male_mass_scale = 0.98;
  double inertia_scale = 1.05;
  Eigen::Vector4d female_efficiency{0.97, 1.00, 0.98, 1.02};
  Eigen::Vector4d male_efficiency{1.01, 0.96, 1.02, 0.99};
};

/// Disturbances and model error of a flight experiment.
struct FlightConditions {
  bool disturbances = true;  ///< gusts and sensor noise on
  GustParameters gust = default_gust();
  SensorNoiseParameters noise = default_noise();
  ModelError model_error{};
  double motor_time_constant_s = 0.05;
  /// Period of the attitude loops [s] (the flight loop's tick). The robot runs its planner and
  /// position loop at 40 Hz and its attitude loop at 1 kHz on the flight-controller board (FACTS).
  /// Run at 40 Hz, the unit's LQI with the makers' weights flips the unit within seconds against a
  /// 0.05 s motor lag (measured); from 100 Hz on it holds. The assembled controller runs entirely at
  /// this period.
  double control_period_s = 0.005;
  /// Period of the unit's position loop [s]: 40 Hz; a whole multiple of control_period_s.
  double position_period_s = 0.025;
  std::uint64_t seed = 1;

  /// σ = (0.15, 0.15, 0.05) N, correlation 1 s: a gentle indoor draught.
  static GustParameters default_gust();
  /// The dynamics library's motion-capture and IMU defaults, enabled.
  static SensorNoiseParameters default_noise();
};

/// The closed loop of `body` following `reference`, starting at rest at reference(0), level {C}.
FlightLoopConfig flight_config(FlightBody body, const FlightConditions& conditions, FlightReference reference);

/// The paper's circle: radius 0.5 m at 1 m altitude, two laps a minute (sec. Experiment).
struct CircleOptions {
  double radius_m = 0.5;
  double altitude_m = 1.0;
  double laps_per_minute = 2.0;
  double duration_s = 60.0;
  double settle_s = 5.0;  ///< RMSE is taken over [settle_s, duration_s]
  double output_period_s = 0.02;
};

/// The circle target at time t: r = c + R (cos ωt, sin ωt, 0), ṙ its derivative, yaw 0.
FlightReference circle_reference(const CircleOptions& options);

/// Result of one closed-loop run.
struct FlightRunResult {
  FlightBody body = FlightBody::kAssembled;
  RunStatus status = RunStatus::kCompleted;
  std::string message;
  double position_rmse_m = 0.0;  ///< ‖r − r_des‖ RMS over the evaluation window [m]
  double max_position_error_m = 0.0;
  double max_abs_yaw_torque_nm = 0.0;  ///< max |τ_z| of the delivered wrench [N·m]
  double max_thrust_n = 0.0;           ///< max actual rotor thrust [N]
  double max_tilt_rad = 0.0;           ///< max angle between the body z axis and {W} z [rad]
  long samples = 0;
  SolverStatistics statistics;
};

/// Runs `config` to `end_time_s` with the run's random stream seeded by `seed`, and evaluates the
/// position error against its reference over [evaluate_from_s, end_time_s].
FlightRunResult run_flight(FlightBody body, const FlightLoopConfig& config, double end_time_s, double evaluate_from_s,
                           double output_period_s, std::uint64_t seed);

/// The circle for one body.
FlightRunResult run_circle(FlightBody body, const FlightConditions& conditions, const CircleOptions& options = {});

/// Hover at (0, 0, 1) m for `duration_s`, then a yaw step of `yaw_step_rad`; reports the largest
/// yaw torque the body delivers while turning (the paper compares unit and assembled yaw torque).
FlightRunResult run_yaw_step(FlightBody body, const FlightConditions& conditions, double yaw_step_rad = 1.0,
                             double duration_s = 6.0);

}  // namespace trady
