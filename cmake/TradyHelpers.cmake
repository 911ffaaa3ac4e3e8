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
  # Remembered for trady_install_package: every library is a component of the package, and the
  # packages and trady libraries it links (read from the target at the end of the configure step)
  # decide what tradyConfig.cmake finds when that component is requested.
  set_property(GLOBAL APPEND PROPERTY TRADY_EXPORTED_LIBRARIES ${name})
endfunction()

# Applies our warning flags to an executable target.
function(trady_warnings target)
  target_compile_options(${target} PRIVATE ${TRADY_WARNING_FLAGS})
endfunction()

# _trady_dependency_package(<dep> <out-package> <out-boost-component>): the package that provides the
# link item <dep> of an exported library ("" for a plain system library such as m or dl), and for a
# Boost library its component ("" for the header-only Boost::headers). The package names are those of
# the find_package() calls in the root CMakeLists.txt; their versions and options are in
# _TRADY_PACKAGE_FIND_ARGS_<package> below.
function(_trady_dependency_package dep out_package out_boost_component)
  set(package "")
  set(boost_component "")
  if(dep MATCHES "^SUNDIALS::")
    set(package SUNDIALS)
  elseif(dep STREQUAL "Eigen3::Eigen")
    set(package Eigen3)
  elseif(dep MATCHES "^Boost::(.+)$")
    set(package Boost)
    if(NOT CMAKE_MATCH_1 STREQUAL "headers" AND NOT CMAKE_MATCH_1 STREQUAL "boost")
      set(boost_component ${CMAKE_MATCH_1})
    endif()
  elseif(dep MATCHES "^nlohmann_json::")
    set(package nlohmann_json)
  elseif(dep MATCHES "^NLopt::")
    set(package NLopt)
  elseif(dep STREQUAL "yaml-cpp" OR dep MATCHES "^yaml-cpp::")
    set(package yaml-cpp)
  elseif(dep STREQUAL "CLI11::CLI11")
    set(package CLI11)
  elseif(dep MATCHES "^rapidcheck")
    set(package rapidcheck)
  elseif(dep MATCHES "^GTest::")
    set(package GTest)
  elseif(dep STREQUAL "Threads::Threads")
    set(package Threads)
  elseif(dep MATCHES "::" OR TARGET ${dep})
    message(FATAL_ERROR "trady_install_package: an exported trady library links '${dep}', but "
      "tradyConfig.cmake does not know which package provides it. Add a case for it in "
      "_trady_dependency_package (cmake/TradyHelpers.cmake).")
  endif()
  set(${out_package} "${package}" PARENT_SCOPE)
  set(${out_boost_component} "${boost_component}" PARENT_SCOPE)
endfunction()

# The version and options each package is found with (as in the root CMakeLists.txt); none: just the name.
set(_TRADY_PACKAGE_FIND_ARGS_SUNDIALS 6)
set(_TRADY_PACKAGE_FIND_ARGS_Eigen3 3.4 NO_MODULE)
set(_TRADY_PACKAGE_FIND_ARGS_Boost 1.74)
set(_TRADY_PACKAGE_FIND_ARGS_nlohmann_json 3)

# _trady_component_data(<out-var>): the CMake code that tradyConfig.cmake uses to find, per requested
# component, only the packages that component needs. For every exported library (a component) it
# records, from the target's LINK_LIBRARIES and INTERFACE_LINK_LIBRARIES (so that target_link_libraries()
# calls after trady_add_library count too), the trady libraries and the packages it links, publicly or
# privately: the libraries are static, so a private dependency reaches the consumer as
# $<LINK_ONLY:...> and must be found as well. It then closes the trady dependencies transitively
# (automata -> guards) and writes, per component, the closure and the packages of the closure:
#   set(_trady_closure_<c> <c> <trady components it links, transitively>)
#   set(_trady_packages_<c> <packages of those components>)
#   set(_trady_boost_components_<c> <Boost components of those components>)
# plus the list of components, the packages in a fixed order and the find_package() arguments of each.
function(_trady_component_data out_var)
  get_property(libraries GLOBAL PROPERTY TRADY_EXPORTED_LIBRARIES)
  set(all_packages "")
  foreach(library IN LISTS libraries)
    set(trady_deps_${library} "")
    set(packages_${library} "")
    set(boost_${library} "")
    get_target_property(link trady_${library} LINK_LIBRARIES)
    get_target_property(interface trady_${library} INTERFACE_LINK_LIBRARIES)
    foreach(dep IN LISTS link interface)
      if(dep MATCHES "-NOTFOUND$" OR dep MATCHES "^\\$<BUILD_INTERFACE:")
        continue()  # no property, or not exported
      endif()
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
      string(REGEX REPLACE "^\\$<INSTALL_INTERFACE:(.*)>$" "\\1" dep "${dep}")
      if(dep MATCHES "^trady(::|_)(.+)$")
        set(other ${CMAKE_MATCH_2})
        if(NOT other IN_LIST libraries)
          message(FATAL_ERROR "trady_install_package: trady::${library} links '${dep}', which is not a "
            "library made by trady_add_library and so is not exported with it.")
        endif()
        list(APPEND trady_deps_${library} ${other})
        continue()
      endif()
      _trady_dependency_package("${dep}" package boost_component)
      if(package)
        list(APPEND packages_${library} ${package})
        list(APPEND all_packages ${package})
      endif()
      if(boost_component)
        list(APPEND boost_${library} ${boost_component})
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES all_packages)

  list(JOIN libraries " " components)
  list(JOIN all_packages " " package_order)
  set(code "set(_trady_components ${components})\n")
  string(APPEND code "set(_trady_package_order ${package_order})\n")
  foreach(package IN LISTS all_packages)
    if(DEFINED _TRADY_PACKAGE_FIND_ARGS_${package})
      list(JOIN _TRADY_PACKAGE_FIND_ARGS_${package} " " find_args)
      string(APPEND code "set(_trady_find_args_${package} ${find_args})\n")
    endif()
  endforeach()

  foreach(library IN LISTS libraries)
    # Closure over the trady dependencies, the library itself first.
    set(closure ${library})
    set(pending ${trady_deps_${library}})
    while(pending)
      list(POP_FRONT pending next)
      if(NOT next IN_LIST closure)
        list(APPEND closure ${next})
        list(APPEND pending ${trady_deps_${next}})
      endif()
    endwhile()
    set(needed "")
    set(boost "")
    foreach(member IN LISTS closure)
      list(APPEND needed ${packages_${member}})
      list(APPEND boost ${boost_${member}})
    endforeach()
    # In the fixed package order, so that every component finds its packages in the same order.
    set(packages "")
    foreach(package IN LISTS all_packages)
      if(package IN_LIST needed)
        list(APPEND packages ${package})
      endif()
    endforeach()
    list(REMOVE_DUPLICATES boost)
    list(JOIN closure " " closure)
    list(JOIN packages " " packages)
    if(NOT packages)
      set(packages [[""]])
    endif()
    list(JOIN boost " " boost)
    string(APPEND code "set(_trady_closure_${library} ${closure})\n")
    string(APPEND code "set(_trady_packages_${library} ${packages})\n")
    if(boost)
      string(APPEND code "set(_trady_boost_components_${library} ${boost})\n")
    endif()
  endforeach()
  set(${out_var} "${code}" PARENT_SCOPE)
endfunction()

# Installs tradyTargets.cmake, tradyConfig.cmake and tradyConfigVersion.cmake into
# <prefix>/lib/cmake/trady. Call once, at the end of the root CMakeLists.txt.
function(trady_install_package)
  include(CMakePackageConfigHelpers)
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/trady)
  _trady_component_data(TRADY_COMPONENT_DATA)
  install(EXPORT tradyTargets NAMESPACE trady:: DESTINATION ${config_dir})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tradyConfig.cmake.in
    ${PROJECT_BINARY_DIR}/tradyConfig.cmake INSTALL_DESTINATION ${config_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/tradyConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/tradyConfig.cmake ${PROJECT_BINARY_DIR}/tradyConfigVersion.cmake
          DESTINATION ${config_dir})
endfunction()
