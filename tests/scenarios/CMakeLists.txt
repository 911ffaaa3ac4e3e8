trady_add_test(scenario_test SOURCES scenario_test.cpp LIBS trady::scenarios)
# The example scenario files, read by the test from the source tree.
target_compile_definitions(scenario_test PRIVATE TRADY_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

# A run's scenario.yaml replays it bit for bit (every shipped scenario, whole missions).
trady_add_test(scenario_replay_test SOURCES replay_test.cpp LIBS trady::scenarios)
target_compile_definitions(scenario_replay_test PRIVATE TRADY_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
