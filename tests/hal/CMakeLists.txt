# HAL tests carry the label "hal" (run under qemu-aarch64 by `make test-arm64`).
add_subdirectory(protocols)
include(${CMAKE_CURRENT_SOURCE_DIR}/serial.cmake)

# The executor, the simulated plant and the sim backend (software in the loop).
trady_add_test(hal_executor_test SOURCES executor_test.cpp LIBS trady::hal trady::scenarios LABELS hal)
# One table of semantics rules against the simulator (both guard semantics) and the generic executor.
trady_add_test(hal_semantics_table_test SOURCES semantics_table_test.cpp LIBS trady::hal LABELS hal)
trady_add_test(hal_device_handle_test SOURCES device_handle_test.cpp LIBS trady::hal LABELS hal)
# Hardware in the loop on one machine: the emulators over pseudo-terminals in front of the plant.
trady_add_test(hal_emulated_test SOURCES emulated_test.cpp LIBS trady::hal_hil trady::scenarios LABELS hal)
trady_add_test(hal_deploy_config_test SOURCES deploy_config_test.cpp LIBS trady::hal LABELS hal)
trady_add_test(hal_interlock_property_test SOURCES interlock_property_test.cpp LIBS trady::hal trady::scenarios LABELS hal)
