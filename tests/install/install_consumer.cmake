# cmake -DTRADY_BINARY_DIR=... -DCONSUMER_SOURCE_DIR=... -DWORK_DIR=... [-DCONFIG=...]
#       [-DGENERATOR=...] [-DCXX_COMPILER=...] -P install_consumer.cmake
#
# 1. cmake --install TRADY_BINARY_DIR --prefix WORK_DIR/prefix
# 2. configure and build CONSUMER_SOURCE_DIR in WORK_DIR/build with CMAKE_PREFIX_PATH=WORK_DIR/prefix
# 3. run the consumer and check what it prints
cmake_minimum_required(VERSION 3.25)

foreach(var TRADY_BINARY_DIR CONSUMER_SOURCE_DIR WORK_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "install_consumer.cmake: pass -D${var}=...")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()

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

set(configure_args -S ${CONSUMER_SOURCE_DIR} -B ${build} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${CONFIG})
if(GENERATOR)
  list(APPEND configure_args -G ${GENERATOR})
endif()
if(CXX_COMPILER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
run("configure consumer" ${CMAKE_COMMAND} ${configure_args})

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

if(EXISTS ${build}/${CONFIG}/trady_consumer)
  set(exe ${build}/${CONFIG}/trady_consumer)
else()
  set(exe ${build}/trady_consumer)
endif()
run("run consumer" ${exe})
if(NOT out MATCHES "locations: 2")
  message(FATAL_ERROR "install_consumer: expected 'locations: 2' from the consumer, got:\n${out}")
endif()
string(STRIP "${out}" out)
message(STATUS "install_consumer: ${out}")
