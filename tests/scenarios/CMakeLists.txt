trady_add_test(scenario_test SOURCES scenario_test.cpp LIBS trady::scenarios)
# The example scenario files, read by the test from the source tree.
target_compile_definitions(scenario_test PRIVATE TRADY_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
