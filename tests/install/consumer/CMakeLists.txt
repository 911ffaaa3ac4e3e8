# A project outside trady that uses an installed trady through find_package (tests/install).
cmake_minimum_required(VERSION 3.25)
project(trady_consumer LANGUAGES CXX)

find_package(trady REQUIRED)
foreach(component automata examples)
  if(NOT TARGET trady::${component})
    message(FATAL_ERROR "the installed trady package does not export trady::${component}")
  endif()
endforeach()

add_executable(trady_consumer main.cpp)
target_link_libraries(trady_consumer PRIVATE trady::automata trady::examples)
