#include "trady/verification/fsm_properties.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "trady/automata/discrete_semantics.hpp"
#include "trady/dynamics/constants.hpp"
#include "trady/dynamics/newton_euler.hpp"

namespace trady {
namespace {

using L = MissionLayout;
constexpr int kRotorsPerUnit = L::kRotors / 2;

void require_finite(const char* what, double value) {
  if (!std::isfinite(value)) {
    std::ostringstream out;
    out << what << " must be finite, got " << value;
    throw std::invalid_argument(out.str());
  }
}

Eigen::Matrix3d yaw_rotation(double yaw_rad) { return Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).matrix(); }

/// Body attitude R_WB = R_WC R_C of a unit whose {C} frame is level with the given yaw.
Eigen::Quaterniond level_body_attitude(double yaw_rad, const Eigen::Matrix3d& rotation_c) {
  return Eigen::Quaterniond(yaw_rotation(yaw_rad) * rotation_c).normalized();
}

std::string describe_edges(const HybridAutomaton& automaton, const std::vector<EdgeId>& edges) {
  std::string out;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    out += (i == 0 ? "" : ", ") + automaton.describe_edge(edges[i]);
  }
  return out;
}

/// The state and discrete variables after firing `edge` at (t, x).
std::pair<StateVector, StateVector> outcome(const HybridAutomaton& automaton, EdgeId edge, double t, ConstStateRef x,
                                            ConstStateRef d) {
  StateVector discrete = d;
  const Edge& e = automaton.edge(edge);
  StateVector post = e.reset ? e.reset(t, x, discrete) : StateVector(x);
  return {std::move(post), std::move(discrete)};
}

bool same(const StateVector& a, const StateVector& b) { return a.size() == b.size() && (a.array() == b.array()).all(); }

}  // namespace

std::optional<std::string> highest_priority_conflict(const HybridAutomaton& automaton, LocationId location, double t,
                                                     ConstStateRef x, ConstStateRef discrete, DeterminismRule rule) {
  const std::vector<EdgeId> enabled = highest_priority_enabled_edges(automaton, location, t, x, discrete);
  if (enabled.size() < 2) return std::nullopt;
  const std::string where = "in " + automaton.location(location).name + " at t = " + std::to_string(t) + " s, ";
  const std::string priority = std::to_string(automaton.edge(enabled.front()).priority);
  if (rule == DeterminismRule::kSingleEdge) {
    return where + std::to_string(enabled.size()) + " edges of priority " + priority +
           " are enabled: " + describe_edges(automaton, enabled);
  }
  const EdgeId first = enabled.front();
  const auto [first_state, first_discrete] = outcome(automaton, first, t, x, discrete);
  for (std::size_t i = 1; i < enabled.size(); ++i) {
    const EdgeId other = enabled[i];
    if (automaton.target(other) != automaton.target(first)) {
      return where + "edges of priority " + priority +
             " to different locations are enabled: " + describe_edges(automaton, enabled);
    }
    const auto [state, other_discrete] = outcome(automaton, other, t, x, discrete);
    if (!same(state, first_state) || !same(other_discrete, first_discrete)) {
      return where + automaton.describe_edge(first) + " and " + automaton.describe_edge(other) + " (priority " +
             priority + ") are both enabled and go to the same location, but their resets give different " +
             (same(state, first_state) ? "discrete variables" : "states");
    }
  }
  return std::nullopt;
}

StateVector mission_state_from_relative_pose(const MissionConfig& config, const MissionModels& models,
                                             const RelativePose& male_in_female, double female_yaw_rad,
                                             double altitude_m, double clock_s, double assembly_clock_s) {
  for (int i = 0; i < 3; ++i)
    require_finite("mission_state_from_relative_pose: male_in_female.position_m", male_in_female.position_m[i]);
  require_finite("mission_state_from_relative_pose: male_in_female.yaw_rad", male_in_female.yaw_rad);
  require_finite("mission_state_from_relative_pose: female_yaw_rad", female_yaw_rad);
  require_finite("mission_state_from_relative_pose: altitude_m", altitude_m);
  require_finite("mission_state_from_relative_pose: clock_s", clock_s);
  require_finite("mission_state_from_relative_pose: assembly_clock_s", assembly_clock_s);

  // The guards read r + bias: place the male so that the measured offset, rotated into the female's
  // measured {C} frame R_z(ψ_f), is the requested position.
  const Eigen::Vector3d female_position(0.0, 0.0, altitude_m);
  const Eigen::Vector3d male_position = female_position + config.female.position_bias_m - config.male.position_bias_m +
                                        yaw_rotation(female_yaw_rad) * male_in_female.position_m;

  StateVector x = StateVector::Zero(L::kSeparateSize);
  x.segment<RigidBodyState::kSize>(L::kFemale) = make_rigid_body_state(
      female_position, Eigen::Vector3d::Zero(), level_body_attitude(female_yaw_rad, models.female_rotation_c));
  x.segment<RigidBodyState::kSize>(L::kMale) =
      make_rigid_body_state(male_position, Eigen::Vector3d::Zero(),
                            level_body_attitude(female_yaw_rad + male_in_female.yaw_rad, models.male_rotation_c));
  x.segment<kRotorsPerUnit>(L::kSeparateThrusts).setConstant(models.female_body.mass_kg * kGravity_mps2 / 4.0);
  x.segment<kRotorsPerUnit>(L::kSeparateThrusts + kRotorsPerUnit)
      .setConstant(models.male_body.mass_kg * kGravity_mps2 / 4.0);
  x[L::kSeparateClock] = clock_s;
  x[L::kSeparateAssemblyClock] = assembly_clock_s;
  return x;
}

StateVector mission_docked_state(const MissionModels& models, const Eigen::Vector3d& pair_position_m,
                                 const Eigen::Quaterniond& pair_attitude, double clock_s, double assembly_clock_s) {
  for (int i = 0; i < 3; ++i) require_finite("mission_docked_state: pair_position_m", pair_position_m[i]);
  for (int i = 0; i < 4; ++i) require_finite("mission_docked_state: pair_attitude", pair_attitude.coeffs()[i]);
  require_finite("mission_docked_state: clock_s", clock_s);
  require_finite("mission_docked_state: assembly_clock_s", assembly_clock_s);
  if (pair_attitude.norm() < 1e-12) throw std::invalid_argument("mission_docked_state: pair_attitude is zero");

  StateVector x = StateVector::Zero(L::kDockedSize);
  x.segment<RigidBodyState::kSize>(L::kPair) =
      make_rigid_body_state(pair_position_m, Eigen::Vector3d::Zero(), pair_attitude.normalized());
  x.segment<L::kRotors>(L::kDockedThrusts).setConstant(models.pair_body.mass_kg * kGravity_mps2 / L::kRotors);
  x[L::kDockedClock] = clock_s;
  x[L::kDockedAssemblyClock] = assembly_clock_s;
  return x;
}

}  // namespace trady
