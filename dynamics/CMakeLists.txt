# trady::dynamics — rotor configuration and allocation, mass properties, rigid-body dynamics,
# motors and disturbances. Depends on Eigen only (DESIGN.md).
trady_add_library(dynamics
  SOURCES
    src/rotor_configuration.cpp
    src/body_properties.cpp
    src/assembly.cpp
    src/static_thrust.cpp
    src/newton_euler.cpp
    src/motor_model.cpp
    src/gust.cpp
    src/sensor_noise.cpp
    src/interaction_force.cpp
    src/disturbances.cpp
    src/rigid_coupling.cpp
    src/docking_mechanism.cpp
  PUBLIC_DEPS Eigen3::Eigen)
