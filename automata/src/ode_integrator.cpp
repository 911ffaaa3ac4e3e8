#include "ode_integrator.hpp"

#include "cvode_integrator.hpp"
#include "erk_integrator.hpp"

namespace trady::detail {

std::unique_ptr<OdeIntegrator> make_integrator(const SundialsContext& context, int dimension,
                                               const IntegratorSettings& settings) {
  if (is_explicit_runge_kutta(settings.method)) return std::make_unique<ErkIntegrator>(context, dimension, settings);
  return std::make_unique<CvodeIntegrator>(context, dimension, settings);
}

}  // namespace trady::detail
