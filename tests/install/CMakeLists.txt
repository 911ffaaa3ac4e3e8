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
