# Shared CMake helpers: warning flags for our own code, one library target per folder,
# and the install/export rules that make find_package(trady) work.

set(TRADY_WARNING_FLAGS -Wall -Wextra -Wpedantic -Werror)
# GCC 12 at -O3 (Release) reports a false -Wrestrict inside libstdc++ for `"literal" + std::string&&`
# (GCC bug 105329/105651); it is not about our code, so silence that one warning on GCC < 13.
list(APPEND TRADY_WARNING_FLAGS
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)

# trady_add_library(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates trady_<name> with alias trady::<name>, public headers in <folder>/include.
function(trady_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target trady_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(trady::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME trady_${name}
                                             POSITION_INDEPENDENT_CODE ON)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE ${TRADY_WARNING_FLAGS})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  install(TARGETS ${target} EXPORT tradyTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  # Remembered for trady_install_package, which find_dependency()s what these targets link.
  set_property(GLOBAL APPEND PROPERTY TRADY_EXPORTED_LIBRARIES ${name})
endfunction()

# Applies our warning flags to an executable target.
function(trady_warnings target)
  target_compile_options(${target} PRIVATE ${TRADY_WARNING_FLAGS})
endfunction()

# _trady_find_dependency_calls(<out-var>): the find_dependency() lines for every package that an
# exported library links, publicly or privately (a static library's private deps reach the consumer
# as $<LINK_ONLY:...>), read from the targets themselves so that later target_link_libraries() calls
# count too. Versions and options match the find_package() calls in the root CMakeLists.txt.
function(_trady_find_dependency_calls out_var)
  get_property(libraries GLOBAL PROPERTY TRADY_EXPORTED_LIBRARIES)
  set(deps "")
  foreach(library IN LISTS libraries)
    get_target_property(link trady_${library} LINK_LIBRARIES)
    get_target_property(interface trady_${library} INTERFACE_LINK_LIBRARIES)
    foreach(dep IN LISTS link interface)
      if(dep MATCHES "-NOTFOUND$" OR dep MATCHES "^\\$<BUILD_INTERFACE:")
        continue()  # no property, or not exported
      endif()
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
      list(APPEND deps "${dep}")
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES deps)
  set(packages "")
  set(boost_components "")
  foreach(dep IN LISTS deps)
    if(dep MATCHES "^trady::")
      continue()  # one of ours, exported in tradyTargets.cmake
    elseif(dep MATCHES "^SUNDIALS::")
      list(APPEND packages "SUNDIALS 6")
    elseif(dep STREQUAL "Eigen3::Eigen")
      list(APPEND packages "Eigen3 3.4 NO_MODULE")
    elseif(dep MATCHES "^Boost::(.+)$")
      if(NOT CMAKE_MATCH_1 STREQUAL "headers" AND NOT CMAKE_MATCH_1 STREQUAL "boost")
        list(APPEND boost_components ${CMAKE_MATCH_1})
      endif()
      list(APPEND packages "Boost 1.74")
    elseif(dep MATCHES "^nlohmann_json::")
      list(APPEND packages "nlohmann_json 3")
    elseif(dep MATCHES "^NLopt::")
      list(APPEND packages "NLopt")
    elseif(dep STREQUAL "yaml-cpp" OR dep MATCHES "^yaml-cpp::")
      list(APPEND packages "yaml-cpp")
    elseif(dep STREQUAL "CLI11::CLI11")
      list(APPEND packages "CLI11")
    elseif(dep STREQUAL "rapidcheck")
      list(APPEND packages "rapidcheck")
    elseif(dep STREQUAL "Threads::Threads")
      list(APPEND packages "Threads")
    elseif(dep MATCHES "::" OR TARGET ${dep})
      message(FATAL_ERROR "trady_install_package: an exported trady library links '${dep}', but "
        "tradyConfig.cmake does not know which package provides it. Add a case for it in "
        "_trady_find_dependency_calls (cmake/TradyHelpers.cmake).")
    endif()
    # anything else is a plain system library name (m, dl, …) that needs no package
  endforeach()
  list(REMOVE_DUPLICATES packages)
  list(REMOVE_DUPLICATES boost_components)
  set(calls "")
  foreach(package IN LISTS packages)
    if(package MATCHES "^Boost " AND boost_components)
      list(JOIN boost_components " " components)
      string(APPEND package " COMPONENTS ${components}")
    endif()
    string(APPEND calls "find_dependency(${package})\n")
  endforeach()
  set(${out_var} "${calls}" PARENT_SCOPE)
endfunction()

# Installs tradyTargets.cmake, tradyConfig.cmake and tradyConfigVersion.cmake into
# <prefix>/lib/cmake/trady. Call once, at the end of the root CMakeLists.txt.
function(trady_install_package)
  include(CMakePackageConfigHelpers)
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/trady)
  get_property(libraries GLOBAL PROPERTY TRADY_EXPORTED_LIBRARIES)
  list(JOIN libraries " " TRADY_EXPORTED_LIBRARIES)
  _trady_find_dependency_calls(TRADY_FIND_DEPENDENCIES)
  install(EXPORT tradyTargets NAMESPACE trady:: DESTINATION ${config_dir})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tradyConfig.cmake.in
    ${PROJECT_BINARY_DIR}/tradyConfig.cmake INSTALL_DESTINATION ${config_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/tradyConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/tradyConfig.cmake ${PROJECT_BINARY_DIR}/tradyConfigVersion.cmake
          DESTINATION ${config_dir})
endfunction()
