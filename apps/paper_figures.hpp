#pragma once
// The TRADY paper's flight-experiment figures that the experiment and reproduce commands compare
// against (sec. Experiments). The rotor-design figures (table:op_result) are in
// trady/controllers/rotor_optimizer.hpp, the assembly and disassembly trials in
// trady/verification/campaign_report.hpp.

namespace trady::cli::paper {

// Circle tracking (r 0.5 m at 1 m, two laps a minute): position RMSE [m].
inline constexpr double kCircleRmseFemale_m = 0.041;
inline constexpr double kCircleRmseMale_m = 0.035;
inline constexpr double kCircleRmseAssembled_m = 0.0083;

// The largest yaw torque delivered in a yaw step [N·m]; the paper calls the ratio about 9×.
inline constexpr double kYawTorqueUnit_nm = 0.28;
inline constexpr double kYawTorqueAssembled_nm = 2.4;

// The docking switch (sec. Stability of System Switching).
inline constexpr double kRiseWithTransition_m = 0.065;
inline constexpr double kRiseWithoutTransition_m = 0.39;
inline constexpr double kJumpWithoutTransition_n = 5.0;

}  // namespace trady::cli::paper
