// Cost of one flight-controller cycle (the unit's position loop and LQI attitude loop, the
// assembled pair's fully-actuated cycle with its two distributed copies), of the LQI design (the
// Riccati solve done once per model), and of one second of closed-loop flight on the simulator.
//
// Usage: bench_controller_cycle [--quick]
//   --quick  few repetitions (a smoke test); the default takes the median of 15 samples, each at
//            least 20 ms of repeated calls.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "trady/controllers/dynamics_models.hpp"
#include "trady/robot/flight_experiments.hpp"
#include "trady/robot/flight_laws.hpp"

#ifndef TRADY_BENCH_BUILD_TYPE
#define TRADY_BENCH_BUILD_TYPE "unknown"
#endif

namespace {

using Clock = std::chrono::steady_clock;

trady::EstimatedState hover_estimate(const Eigen::Quaterniond& attitude) {
  trady::EstimatedState s;
  s.position_m = Eigen::Vector3d(0.01, -0.02, 0.98);
  s.velocity_mps = Eigen::Vector3d(0.05, 0.0, -0.01);
  s.attitude = attitude;
  s.body_rate_radps = Eigen::Vector3d(0.02, -0.01, 0.03);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace trady;
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const int samples = quick ? 3 : 15;
  const double min_sample_s = quick ? 0.002 : 0.02;

  std::printf("trady bench_controller_cycle\ndate:     %s\nmachine:  %s\ncpu:      %s\nbuild:    %s\nload avg: %s\n",
              trady::bench::utc_date().c_str(), trady::bench::machine_description().c_str(),
              trady::bench::cpu_model().c_str(), TRADY_BENCH_BUILD_TYPE, trady::bench::load_average().c_str());
  std::printf("timing:   median (fastest) of %d samples, each >= %.0f ms of repeated calls\n\n", samples,
              1e3 * min_sample_s);

  const UnitModel unit = UnitModel::trady_unit();
  const UnderActuatedModel unit_model = under_actuated_model(unit);
  const FullyActuatedModel assembled_model = fully_actuated_model(assemble(unit, unit));
  const FlightTarget target{Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d::Zero(), 0.1};
  Eigen::VectorXd thrusts(8);

  UnderActuatedGains gains;
  gains.attitude_period_s = 0.005;
  UnderActuatedController unit_controller(unit_model, gains, 0.025);
  const EstimatedState unit_state = hover_estimate(Eigen::Quaterniond(unit_model.rotation_c));
  const UnderActuatedTarget unit_target{target.position_m, target.velocity_mps, target.yaw_rad};
  const trady::bench::Timing position = trady::bench::time_per_call(
      [&] { (void)unit_controller.update_position(unit_state, unit_target); }, samples, min_sample_s);
  const trady::bench::Timing lqi =
      trady::bench::time_per_call([&] { (void)unit_controller.update_attitude(unit_state); }, samples, min_sample_s);
  const trady::bench::Timing lqi_design = trady::bench::time_per_call(
      [&] { const LqiAttitude design(unit_model.inertia_kgm2, unit_model.q_tran_c, unit_model.q_rot_c); }, samples,
      min_sample_s);

  AssembledFlightLaw assembled(assembled_model, FullyActuatedGains{}, 0.005);
  const EstimatedState assembled_state = hover_estimate(Eigen::Quaterniond::Identity());
  assembled.initialize(assembled_state, target);
  const trady::bench::Timing assembled_cycle = trady::bench::time_per_call(
      [&] { assembled.compute(0.0, assembled_state, target, thrusts); }, samples, min_sample_s);
  FullyActuatedController one_copy(assembled_model, FullyActuatedGains{}, 0.005, RotorSlice::trady_unit(0));
  const FullyActuatedTarget copy_target{target.position_m, target.velocity_mps, Eigen::Vector3d(0, 0, 0.1)};
  const trady::bench::Timing copy_cycle =
      trady::bench::time_per_call([&] { (void)one_copy.update(assembled_state, copy_target); }, samples, min_sample_s);

  std::printf("%-52s %12s %12s\n", "operation", "median [us]", "fastest [us]");
  auto row = [](const char* name, const trady::bench::Timing& t) {
    std::printf("%-52s %12.3f %12.3f\n", name, t.median_us, t.fastest_us);
  };
  row("unit: position loop (update_position, 40 Hz)", position);
  row("unit: LQI attitude loop (update_attitude)", lqi);
  row("unit: LQI design (CARE, once per model)", lqi_design);
  row("assembled: one unit's copy (update, 4 rotors)", copy_cycle);
  row("assembled: both copies (8 rotors)", assembled_cycle);

  // One simulated second of closed-loop flight (CVODE, 200 Hz controller ticks), calm air.
  FlightConditions calm;
  calm.disturbances = false;
  std::printf("\n%-52s %12s %12s\n", "closed loop, 10 s simulated (calm)", "wall [ms]", "real-time x");
  for (FlightBody body : {FlightBody::kFemaleUnit, FlightBody::kAssembled}) {
    const FlightReference hover = [](double) {
      FlightTarget t;
      t.position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
      return t;
    };
    const FlightLoopConfig config = flight_config(body, calm, hover);
    std::vector<double> walls;
    for (int s = 0; s < (quick ? 1 : 5); ++s) {
      const auto start = Clock::now();
      const FlightRunResult r = run_flight(body, config, 10.0, 0.0, 0.05, 1);
      walls.push_back(std::chrono::duration<double>(Clock::now() - start).count());
      if (r.status != RunStatus::kCompleted) {
        std::printf("run failed: %s\n", r.message.c_str());
        return 1;
      }
    }
    std::sort(walls.begin(), walls.end());
    const double wall = walls[walls.size() / 2];
    std::printf("%-52s %12.1f %12.1f\n", std::string(to_string(body)).c_str(), 1e3 * wall, 10.0 / wall);
  }
  std::printf("\nratios: LQI loop / position loop %.2f; both assembled copies / one copy %.2f\n",
              lqi.median_us / position.median_us, assembled_cycle.median_us / copy_cycle.median_us);
  return 0;
}
