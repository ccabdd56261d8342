# A plain CMake consumer of hamilton, in one of two modes:
#   cmake -S . -B b -DCMAKE_PREFIX_PATH=<install prefix>      find_package against an install
#   cmake -S . -B b -DHAMILTON_SOURCE_DIR=<hamilton checkout>  add_subdirectory of the sources
# It also checks what a consumer must (and must not) get from hamilton.
cmake_minimum_required(VERSION 3.16)
project(hamilton_cmake_consumer LANGUAGES CXX)

include(CTest)  # BUILD_TESTING is ON here: hamilton must still not build its own tests

if(HAMILTON_SOURCE_DIR)
  add_subdirectory("${HAMILTON_SOURCE_DIR}" hamilton)
  # As a subproject, hamilton builds nothing of its own: no tests, no header check, no
  # examples, no install rules.
  get_directory_property(_subdirs DIRECTORY "${HAMILTON_SOURCE_DIR}" SUBDIRECTORIES)
  if(_subdirs)
    message(FATAL_ERROR "hamilton added its own subdirectories as a subproject: ${_subdirs}")
  endif()
  foreach(_target IN ITEMS hamilton_header_check hamilton_test_references hamilton_warnings)
    if(TARGET ${_target})
      message(FATAL_ERROR "hamilton defined its internal target ${_target} as a subproject")
    endif()
  endforeach()
  set(_mode add_subdirectory)
else()
  # SameMajorVersion: 0.x must not satisfy a request for 1.0.
  find_package(hamilton 1.0 QUIET)
  if(hamilton_FOUND)
    message(FATAL_ERROR "find_package(hamilton 1.0) accepted hamilton ${hamilton_VERSION}")
  endif()
  find_package(hamilton 0.1 REQUIRED)
  message(STATUS "hamilton ${hamilton_VERSION} from ${hamilton_DIR}")
  set(_mode find_package)
endif()

if(NOT TARGET hamilton::hamilton)
  message(FATAL_ERROR "no target hamilton::hamilton")
endif()
# Nothing but include paths, C++17 and Eigen may reach consumers: no warning flags, no definitions.
foreach(_property IN ITEMS INTERFACE_COMPILE_OPTIONS INTERFACE_COMPILE_DEFINITIONS INTERFACE_LINK_OPTIONS)
  get_target_property(_value hamilton::hamilton ${_property})
  if(_value)
    message(FATAL_ERROR "hamilton::hamilton leaks ${_property}: ${_value}")
  endif()
endforeach()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hamilton::hamilton)
# The consumer's own strict warnings also apply to hamilton's headers in add_subdirectory mode.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror)
endif()
add_test(NAME consumer.${_mode} COMMAND consumer)
