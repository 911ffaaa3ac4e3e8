# The hardware abstraction layer: device interfaces with a lifecycle, protocol codecs, backends
# (simulated plant, serial servos and flight controllers, sysfs PWM), the real-time executor that runs
# the mission automaton on them, safety, and device emulators on pseudo-terminals.
add_subdirectory(protocols)

# Serial backends and their sources (TRADY_HAL_SERIAL_SOURCES), kept in their own list.
include(${CMAKE_CURRENT_SOURCE_DIR}/serial_backends.cmake)

find_package(Threads REQUIRED)
trady_add_library(hal
  SOURCES
    src/automaton_executor.cpp
    src/clocks.cpp
    src/deploy_config.cpp
    src/docking_interlock.cpp
    src/executor_log.cpp
    src/flow_world.cpp
    src/mission_executor.cpp
    src/sim_devices.cpp
    src/simulated_plant.cpp
    src/split_esc_bank.cpp
    src/udp_state_source.cpp
    ${TRADY_HAL_SERIAL_SOURCES}
  PUBLIC_DEPS trady::robot trady::hal_protocols trady::scenarios trady::specs
  PRIVATE_DEPS Threads::Threads)

add_subdirectory(emulators)

# Hardware in the loop on one machine: the simulated plant behind the emulators (`--hal emulated`).
trady_add_library(hal_hil
  SOURCES src/emulated_world.cpp
  PUBLIC_DEPS trady::hal trady::hal_emulators)
