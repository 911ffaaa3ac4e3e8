include(GoogleTest)

# trady_add_test(<name> SOURCES ... LIBS ...): one GTest executable, its tests discovered by CTest.
# RapidCheck properties read RC_PARAMS (e.g. RC_PARAMS="max_success=1000 seed=42").
function(trady_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  trady_warnings(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} rapidcheck rapidcheck_gtest GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS};unit")
endfunction()

add_subdirectory(guards)
add_subdirectory(dynamics)
add_subdirectory(controllers)
add_subdirectory(automata)
add_subdirectory(examples)
add_subdirectory(robot)
add_subdirectory(scenarios)
add_subdirectory(verification)
if(TRADY_BUILD_APPS)
  add_subdirectory(apps)
endif()
add_subdirectory(install)
