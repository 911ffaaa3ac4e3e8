# cmake -DTRADY_BINARY_DIR=... -DCONSUMER_SOURCE_DIR=... -DWORK_DIR=... [-DCONFIG=...]
#       [-DGENERATOR=...] [-DCXX_COMPILER=...] [-DEXECUTABLE=trady_consumer] [-DEXPECT=<regex>]
#       [-DDISABLE_PACKAGES=<p>,<p>...] [-DREJECT=<components>=<regex>,...] -P install_consumer.cmake
#
# 1. cmake --install TRADY_BINARY_DIR --prefix WORK_DIR/prefix
# 2. configure and build CONSUMER_SOURCE_DIR in WORK_DIR/build with CMAKE_PREFIX_PATH=WORK_DIR/prefix
#    and CMAKE_DISABLE_FIND_PACKAGE_<p>=ON for every package of DISABLE_PACKAGES (a find_package(<p>
#    REQUIRED), as find_dependency() makes it, then fails)
# 3. run the consumer's EXECUTABLE and check that what it prints matches EXPECT
# 4. for each <components>=<regex> of REJECT (components separated by +), configure the consumer
#    once more with -DTRADY_COMPONENTS=<components> and the same packages disabled: that must fail
#    with a message matching <regex>
cmake_minimum_required(VERSION 3.25)

foreach(var TRADY_BINARY_DIR CONSUMER_SOURCE_DIR WORK_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "install_consumer.cmake: pass -D${var}=...")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()
if(NOT EXECUTABLE)
  set(EXECUTABLE trady_consumer)
endif()
if(NOT DEFINED EXPECT)
  set(EXPECT "locations: 2")
endif()
# Lists come comma-separated: a ';' would split the argument on the add_test() command line.
string(REPLACE "," ";" DISABLE_PACKAGES "${DISABLE_PACKAGES}")
string(REPLACE "," ";" REJECT "${REJECT}")

set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install_consumer: ${step} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run("install" ${CMAKE_COMMAND} --install ${TRADY_BINARY_DIR} --prefix ${prefix} --config ${CONFIG})
if(NOT EXISTS ${prefix}/lib/cmake/trady/tradyConfig.cmake)
  file(GLOB_RECURSE configs RELATIVE ${prefix} ${prefix}/*tradyConfig.cmake)
  message(FATAL_ERROR "install_consumer: no lib/cmake/trady/tradyConfig.cmake in ${prefix} (found: ${configs})")
endif()

set(configure_args -S ${CONSUMER_SOURCE_DIR} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${CONFIG})
if(GENERATOR)
  list(APPEND configure_args -G ${GENERATOR})
endif()
if(CXX_COMPILER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
foreach(package IN LISTS DISABLE_PACKAGES)
  list(APPEND configure_args -DCMAKE_DISABLE_FIND_PACKAGE_${package}=ON)
endforeach()
run("configure consumer" ${CMAKE_COMMAND} ${configure_args} -B ${build})

# The package must come from the scratch prefix, not from some other trady on the machine.
file(STRINGS ${build}/CMakeCache.txt trady_dir_line REGEX "^trady_DIR:")
string(REGEX REPLACE "^trady_DIR:[A-Z]+=" "" trady_dir "${trady_dir_line}")
file(REAL_PATH "${trady_dir}" trady_dir)
file(REAL_PATH "${prefix}" real_prefix)
string(FIND "${trady_dir}" "${real_prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "install_consumer: find_package(trady) used '${trady_dir}', not the install in ${prefix}")
endif()

run("build consumer" ${CMAKE_COMMAND} --build ${build} --config ${CONFIG} -j2)

if(EXISTS ${build}/${CONFIG}/${EXECUTABLE})
  set(exe ${build}/${CONFIG}/${EXECUTABLE})
else()
  set(exe ${build}/${EXECUTABLE})
endif()
run("run consumer" ${exe})
if(NOT out MATCHES "${EXPECT}")
  message(FATAL_ERROR "install_consumer: expected '${EXPECT}' from the consumer, got:\n${out}")
endif()
string(STRIP "${out}" out)
message(STATUS "install_consumer: ${out}")

# Counter-checks: asking for more components must make the configure fail.
set(index 0)
foreach(entry IN LISTS REJECT)
  if(NOT entry MATCHES "^([^=]+)=(.+)$")
    message(FATAL_ERROR "install_consumer: REJECT entries are <components>=<regex>, not '${entry}'")
  endif()
  string(REPLACE "+" ";" components "${CMAKE_MATCH_1}")
  set(regex "${CMAKE_MATCH_2}")
  math(EXPR index "${index} + 1")
  execute_process(COMMAND ${CMAKE_COMMAND} ${configure_args} -B ${WORK_DIR}/reject_${index}
                          "-DTRADY_COMPONENTS=${components}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "install_consumer: configuring the consumer with COMPONENTS ${components} "
      "succeeded, but it should have failed (${regex}):\n${out}\n${err}")
  endif()
  # CMake wraps long messages: match against the text with its white space collapsed.
  string(REGEX REPLACE "[ \t\n]+" " " text "${out} ${err}")
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "install_consumer: configuring the consumer with COMPONENTS ${components} "
      "failed without a message matching '${regex}':\n${out}\n${err}")
  endif()
  message(STATUS "install_consumer: COMPONENTS ${components} rejected as expected (${regex})")
endforeach()
