#include "trady/dynamics/disturbances.hpp"

#include <stdexcept>
#include <string>

namespace trady {

void validate(const DisturbanceParameters& parameters) {
  try {
    validate(parameters.gust);
    validate(parameters.sensor_noise);
    validate(parameters.interaction);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(std::string("DisturbanceParameters: ") + error.what());
  }
}

}  // namespace trady
