#include "trady/robot/mission_model.hpp"

#include <algorithm>
#include <stdexcept>

#include "trady/robot/mission.hpp"

namespace trady {
namespace {

struct Field {
  const char* name;
  const char* unit;
  double min;
  double max;
  const char* description;
};

// The order of the values; defaults are 0 for the offsets, 1 for the factors, the scenario's own
// mass scales. The ranges are those the mission's own campaign draws from (CampaignRanges): the
// mass scales the scenario's ± 0.03 (see ranges_of()).
constexpr Field kFields[] = {
    {"male_offset_x_m", "m", -0.1, 0.1, "added to the male's start position, x {W}"},
    {"male_offset_y_m", "m", -0.1, 0.1, "added to the male's start position, y {W}"},
    {"male_offset_z_m", "m", -0.05, 0.05, "added to the male's start position, z {W}"},
    {"gust_sigma_scale", "", 0.5, 1.5, "factor on the scenario's gust sigma (both units)"},
    {"noise_scale", "", 0.5, 1.5, "factor on the scenario's sensor noise scale"},
    {"female_mass_scale", "", -0.03, 0.03, "the female's mass scale (range: the scenario's ± 0.03)"},
    {"male_mass_scale", "", -0.03, 0.03, "the male's mass scale (range: the scenario's ± 0.03)"},
    {"interaction_gain_scale", "", 0.5, 1.5, "factor on the downwash interaction's gain"},
};
constexpr std::size_t kCount = std::size(kFields);

ParameterValues defaults_of(const MissionConfig& base) {
  return {0.0, 0.0, 0.0, 1.0, 1.0, base.female.mass_scale, base.male.mass_scale, 1.0};
}

// The declared range of value i around the base scenario.
std::pair<double, double> range_of(const MissionConfig& base, std::size_t i) {
  const Field& f = kFields[i];
  if (i == 5) return {base.female.mass_scale + f.min, base.female.mass_scale + f.max};
  if (i == 6) return {base.male.mass_scale + f.min, base.male.mass_scale + f.max};
  return {f.min, f.max};
}

// The automaton of the configuration, declaring the parameters with the values it was built with.
HybridAutomaton declared(const MissionConfig& base, const MissionConfig& config, const ParameterValues& values) {
  AutomatonSpec spec = make_mission(config).to_spec();
  spec.declarations.parameters.clear();
  for (std::size_t i = 0; i < kCount; ++i) {
    const Field& f = kFields[i];
    const auto [lo, hi] = range_of(base, i);
    spec.declarations.parameters.push_back(
        {f.name, f.unit, values[i], std::min(lo, values[i]), std::max(hi, values[i]), f.description});
  }
  return HybridAutomaton::from_spec(std::move(spec));
}

}  // namespace

MissionConfig mission_model_config(const MissionConfig& base, const ParameterValues& values) {
  const ParameterValues v = values.empty() ? defaults_of(base) : values;
  if (v.size() != kCount) {
    throw std::invalid_argument("mission model: expected " + std::to_string(kCount) + " parameter values, got " +
                                std::to_string(v.size()));
  }
  MissionConfig c = base;
  c.male.start_position_m += Eigen::Vector3d(v[0], v[1], v[2]);
  c.disturbances.gust.sigma_n *= v[3];
  c.disturbances.noise.scale *= v[4];
  c.female.mass_scale = v[5];
  c.male.mass_scale = v[6];
  c.disturbances.interaction.gain_n *= v[7];
  c.validate();
  return c;
}

Model mission_model(const MissionConfig& base, std::string name) {
  base.validate();
  Model m = Model::make(
      std::move(name), "the TRADY assembly/disassembly mission of scenario '" + base.name + "'",
      [base](const ParameterValues& v) {
        const ParameterValues values = v.empty() ? defaults_of(base) : v;
        return declared(base, mission_model_config(base, values), values);
      },
      [base](const ParameterValues& v) { return mission_simulation_options(mission_model_config(base, v)); });
  m.base_inputs = [base](const ParameterValues& v) { return mission_input_timeline(mission_model_config(base, v)); };
  return m;
}

}  // namespace trady
