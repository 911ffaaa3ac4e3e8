# A project outside trady that asks the installed package for the automata component only
# (tests/install). install_consumer.cmake configures it with CMAKE_DISABLE_FIND_PACKAGE_<P>=ON for
# the packages that only other components need, so that configuring fails if tradyConfig.cmake
# still looks for them.
cmake_minimum_required(VERSION 3.25)
project(trady_automata_consumer LANGUAGES CXX)

set(TRADY_COMPONENTS automata CACHE STRING "The components to ask find_package(trady) for")
find_package(trady 0.1 REQUIRED COMPONENTS ${TRADY_COMPONENTS})
# trady::automata links trady::guards, so that is usable too.
foreach(component automata guards)
  if(NOT trady_${component}_FOUND OR NOT TARGET trady::${component})
    message(FATAL_ERROR "find_package(trady COMPONENTS ${TRADY_COMPONENTS}) did not provide trady::${component}")
  endif()
endforeach()
if(TRADY_COMPONENTS STREQUAL "automata")
  foreach(package NLopt yaml-cpp rapidcheck GTest CLI11 Threads)
    if(${package}_FOUND)
      message(FATAL_ERROR "find_package(trady COMPONENTS automata) looked for ${package}, which only "
        "other components need")
    endif()
  endforeach()
endif()

add_executable(trady_automata_consumer main.cpp)
target_link_libraries(trady_automata_consumer PRIVATE trady::automata)
