cmake_minimum_required(VERSION 3.16)

# One version, read from package.xml.
file(READ "${CMAKE_CURRENT_LIST_DIR}/package.xml" _hamilton_package_xml)
string(REGEX MATCH "<version>([0-9]+\\.[0-9]+\\.[0-9]+)</version>" _ "${_hamilton_package_xml}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "hamilton: no <version> in package.xml")
endif()
project(hamilton VERSION ${CMAKE_MATCH_1} LANGUAGES CXX)

# Like {fmt}: tests, examples and install rules only by default when hamilton is the top-level
# project, never when a parent project pulls it in with add_subdirectory.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(HAMILTON_IS_TOP_LEVEL ON)
else()
  set(HAMILTON_IS_TOP_LEVEL OFF)
endif()

# An optimised build when nothing is asked for (a plain `cmake -S . -B build`, or colcon without
# --cmake-args): Release. Only for hamilton as the top-level project with a single-config
# generator; a parent project's or the user's choice (-DCMAKE_BUILD_TYPE=Debug, presets) wins.
get_property(_hamilton_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(HAMILTON_IS_TOP_LEVEL AND NOT _hamilton_multi_config AND NOT CMAKE_BUILD_TYPE)
  message(STATUS "hamilton: no CMAKE_BUILD_TYPE given, using Release")
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Debug, Release, RelWithDebInfo, MinSizeRel)" FORCE)
endif()

# Under colcon (which sets COLCON=1 in its environment) hamilton is almost always a dependency
# of the workspace's own packages: a plain `colcon build` installs the headers only, in seconds.
# Its tests and examples are a choice there: colcon build --cmake-args -DHAMILTON_BUILD_TESTS=ON
# (then `colcon test` runs the suite) and -DHAMILTON_BUILD_EXAMPLES=ON.
set(_hamilton_develop ${HAMILTON_IS_TOP_LEVEL})
if(DEFINED ENV{COLCON})
  set(_hamilton_develop OFF)
endif()
option(HAMILTON_BUILD_TESTS "Build the tests (also needs BUILD_TESTING)" ${_hamilton_develop})
option(HAMILTON_INSTALL "Generate the install target" ${HAMILTON_IS_TOP_LEVEL})
option(HAMILTON_BUILD_EXAMPLES "Build the examples" ${_hamilton_develop})
option(HAMILTON_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" OFF)
option(HAMILTON_WERROR "Treat warnings as errors on hamilton's own targets" OFF)
option(HAMILTON_HEADER_CHECK "With the tests: compile every public header alone (target hamilton_header_check)" ON)

find_package(Eigen3 REQUIRED NO_MODULE)  # unversioned: Eigen 5's version file rejects 3.x requests
if(Eigen3_VERSION VERSION_LESS 3.3)
  message(FATAL_ERROR "hamilton needs Eigen >= 3.3, found ${Eigen3_VERSION}")
endif()

include(GNUInstallDirs)

# The library: headers only. Nothing but the include path, C++17 and Eigen reaches consumers.
add_library(hamilton INTERFACE)
add_library(hamilton::hamilton ALIAS hamilton)
target_include_directories(hamilton INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hamilton>)
target_compile_features(hamilton INTERFACE cxx_std_17)
target_link_libraries(hamilton INTERFACE Eigen3::Eigen)

if(HAMILTON_BUILD_TESTS)
  include(CTest)  # defines BUILD_TESTING (ON by default)
endif()
set(_hamilton_tests OFF)
if(HAMILTON_BUILD_TESTS AND BUILD_TESTING)
  set(_hamilton_tests ON)
endif()

# Warnings for hamilton's own tests, benchmarks and examples only (never on the INTERFACE target).
if(_hamilton_tests OR HAMILTON_BUILD_EXAMPLES OR HAMILTON_BUILD_BENCHMARKS)
  include("${CMAKE_CURRENT_LIST_DIR}/cmake/HamiltonWarnings.cmake")
endif()

if(_hamilton_tests)
  add_subdirectory(tests)
  # Code that must not compile (tests/consumer is kept out of colcon's crawl, not out of CMake).
  add_subdirectory(tests/consumer/compile_fail)
endif()
if(HAMILTON_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(HAMILTON_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(HAMILTON_INSTALL)
  include("${CMAKE_CURRENT_LIST_DIR}/cmake/HamiltonInstall.cmake")
endif()

# API reference: `cmake --build <dir> --target docs` (Doxygen; any warning fails, see docs/Doxyfile.in).
include("${CMAKE_CURRENT_LIST_DIR}/cmake/HamiltonDocs.cmake")
