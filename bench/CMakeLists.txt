# Benchmarks: programs that print figures (docs/performance.md). No timed assertions anywhere.

# Shared by the benchmark programs: machine description and a per-call timer.
add_library(trady_bench_support STATIC bench_support.cpp)
trady_warnings(trady_bench_support)

# Event-time accuracy and cost: trady's Simulator (CVODE rootfinding) against a fixed-step RK4.
add_executable(bench_event_accuracy event_accuracy.cpp)
trady_warnings(bench_event_accuracy)
target_link_libraries(bench_event_accuracy PRIVATE trady_bench_support trady::examples trady::automata)
target_compile_definitions(bench_event_accuracy PRIVATE TRADY_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# The program of docs/user-guide.md (a water tank with a fill/drain valve).
add_executable(user_guide_tank user_guide_tank.cpp)
trady_warnings(user_guide_tank)
target_link_libraries(user_guide_tank PRIVATE trady::automata)

# Cost of the rotor-configuration problem: f_min/tau_min evaluations and ISRES runs (docs/results.md).
add_executable(bench_rotor_optimizer rotor_optimizer_bench.cpp)
trady_warnings(bench_rotor_optimizer)
target_link_libraries(bench_rotor_optimizer PRIVATE trady_bench_support trady::controllers)
target_compile_definitions(bench_rotor_optimizer PRIVATE TRADY_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# One flight-controller cycle (unit and assembled), the LQI design and a closed-loop second.
add_executable(bench_controller_cycle controller_cycle_bench.cpp)
trady_warnings(bench_controller_cycle)
target_link_libraries(bench_controller_cycle PRIVATE trady_bench_support trady::robot)
target_compile_definitions(bench_controller_cycle PRIVATE TRADY_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# Real-time factor of the TRADY mission and the shares of rhs, roots and controller (docs/performance.md).
add_executable(bench_mission mission_bench.cpp)
trady_warnings(bench_mission)
target_link_libraries(bench_mission PRIVATE trady_bench_support trady::robot)
target_compile_definitions(bench_mission PRIVATE TRADY_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# The executor's cycle time and jitter in real time, sim and emulated backends (docs/performance.md).
add_executable(bench_executor executor_bench.cpp)
trady_warnings(bench_executor)
target_link_libraries(bench_executor PRIVATE trady_bench_support trady::hal_hil trady::scenarios)
target_compile_definitions(bench_executor PRIVATE TRADY_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# Cost of STL monitoring (trady::specs) on a 60 s trace of the default mission against its simulation (docs/performance.md).
add_executable(bench_specs specs_bench.cpp)
trady_warnings(bench_specs)
target_link_libraries(bench_specs PRIVATE trady_bench_support trady::specs trady::robot)
target_compile_definitions(bench_specs PRIVATE TRADY_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# Smoke tests (label "bench", not "unit"). The root CMakeLists.txt calls enable_testing() only after
# this directory has been added, and add_test() in a directory where testing is not enabled is
# silently dropped, so testing is enabled here too (it applies to this directory and below).
if(TRADY_BUILD_TESTS)
  enable_testing()
  add_test(NAME bench_event_accuracy_quick COMMAND bench_event_accuracy --quick)
  set_tests_properties(bench_event_accuracy_quick PROPERTIES LABELS "bench" TIMEOUT 120)
  add_test(NAME bench_rotor_optimizer_quick COMMAND bench_rotor_optimizer --quick)
  set_tests_properties(bench_rotor_optimizer_quick PROPERTIES LABELS "bench" TIMEOUT 120)
  add_test(NAME bench_controller_cycle_quick COMMAND bench_controller_cycle --quick)
  set_tests_properties(bench_controller_cycle_quick PROPERTIES LABELS "bench" TIMEOUT 120)
  add_test(NAME bench_mission_quick COMMAND bench_mission --end 6 --repeat 1)
  set_tests_properties(bench_mission_quick PROPERTIES LABELS "bench" TIMEOUT 120)
  add_test(NAME bench_specs_quick COMMAND bench_specs --end 6 --repeat 1 --monitor-repeat 1)
  set_tests_properties(bench_specs_quick PROPERTIES LABELS "bench" TIMEOUT 120)
  add_test(NAME bench_executor_quick COMMAND bench_executor --seconds 2)
  set_tests_properties(bench_executor_quick PROPERTIES LABELS "bench" TIMEOUT 60)
  add_test(NAME user_guide_tank COMMAND user_guide_tank ${CMAKE_CURRENT_BINARY_DIR}/user_guide_tank_out)
  set_tests_properties(user_guide_tank PROPERTIES LABELS "bench" TIMEOUT 60)
endif()
