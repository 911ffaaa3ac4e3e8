# install_consumer: installs this build into a scratch prefix, then configures, builds and runs a
# separate project (consumer/) that uses it through find_package(trady). Needs the libraries built
# first (ctest runs after the build).
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DTRADY_BINARY_DIR=${CMAKE_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
    -DCONFIG=$<CONFIG>
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 300)

# install_automata_only: the same with automata_only/, which asks for COMPONENTS automata only.
# Every package that only other components link is disabled (CMAKE_DISABLE_FIND_PACKAGE_<P>), so
# the consumer configures only if tradyConfig.cmake does not look for them: NLopt (controllers),
# yaml-cpp (scenarios), rapidcheck and Threads (verification, hal), and GTest and CLI11, which only
# trady's own tests and command-line tool use. As counter-checks, asking for automata and
# controllers must then fail on NLopt, and asking for an unknown component must fail naming the
# known ones.
set(trady_automata_only_disabled NLopt yaml-cpp rapidcheck Threads GTest CLI11)
list(JOIN trady_automata_only_disabled "," trady_automata_only_disabled)
add_test(NAME install_automata_only
  COMMAND ${CMAKE_COMMAND}
    -DTRADY_BINARY_DIR=${CMAKE_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/automata_only
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_automata_only
    -DCONFIG=$<CONFIG>
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DEXECUTABLE=trady_automata_consumer
    "-DEXPECT=event heat at .* actions beep heater_on"
    -DDISABLE_PACKAGES=${trady_automata_only_disabled}
    "-DREJECT=automata+controllers=CMAKE_DISABLE_FIND_PACKAGE_NLopt,automata+no_such_component=trady has no component no_such_component.*The components are: guards.*automata"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(install_automata_only PROPERTIES LABELS install TIMEOUT 300)
