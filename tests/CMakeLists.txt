# Every tests/test_*.cpp is one GoogleTest executable; its tests are registered with CTest.
# Shared generators, references and tolerances live in tests/support/ (on every test's include
# path). What keeps the suite cheap to build (scripts/build-cost.sh prints each unit's cost):
#   * tests compile at -O2, the optimisation users' builds get, also in a Release build (-O3);
#   * one precompiled header (tests/support/precompiled.hpp: GoogleTest, Eigen, hamilton.hpp),
#     built once and reused by every test (HAMILTON_TEST_PCH, on by default);
#   * heavy instantiations (long double, ceres::Jet, Monte-Carlo campaigns) in units of their
#     own, so that no unit costs more than 30 CPU-s and both cores are busy.
find_package(GTest REQUIRED)
include(GoogleTest)

option(HAMILTON_TEST_PCH "Build hamilton's tests with one precompiled header" ON)
option(HAMILTON_TEST_NO_EXCEPTIONS "Build hamilton's tests with -fno-exceptions (GCC, Clang)" ON)

# Ceres' Jet (header-only part of Debian's libceres-dev) for the autodiff tests; optional.
find_path(HAMILTON_CERES_INCLUDE_DIR ceres/jet.h)
# The full Ceres library (libceres-dev) for test_ceres_manifold and hamilton/ceres.hpp's header
# check; optional: without it both are skipped.
find_package(Ceres QUIET)

# -O2 for the tests in a Release build: what users compile, and about half the compile time of
# -O3 for the same tests (the library's own optimisation level is the consumer's choice).
string(REPLACE "-O3" "-O2" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")

# Eigen's own answers for the cross-checks (decompositions, matrix functions), compiled once.
# One unit per scalar type, so that they build in parallel (tests/support/eigen_reference.hpp).
add_library(hamilton_test_references STATIC "${CMAKE_CURRENT_SOURCE_DIR}/support/eigen_reference_float.cpp"
                                            "${CMAKE_CURRENT_SOURCE_DIR}/support/eigen_reference_double.cpp"
                                            "${CMAKE_CURRENT_SOURCE_DIR}/support/eigen_reference_long_double.cpp"
                                            "${CMAKE_CURRENT_SOURCE_DIR}/support/light_test_registration.cpp")
target_link_libraries(hamilton_test_references PRIVATE hamilton_warnings PUBLIC Eigen3::Eigen GTest::gtest)

# What every test links and sees: the library, the warnings, GoogleTest, tests/support.
add_library(hamilton_test_common INTERFACE)
target_include_directories(hamilton_test_common INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}"
                                                          "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_link_libraries(hamilton_test_common INTERFACE hamilton::hamilton hamilton_warnings hamilton_test_references
                                                    GTest::gtest GTest::gtest_main)
# hamilton throws nothing (every function is noexcept), and robot code is often built without
# exceptions: the tests compile that way by default, which also takes 13 % off their compile time
# (no unwind tables and landing pads for every gtest assertion). CI's clang++ suite builds with
# exceptions (-DHAMILTON_TEST_NO_EXCEPTIONS=OFF), as most users compile.
if(HAMILTON_TEST_NO_EXCEPTIONS AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(hamilton_test_common INTERFACE -fno-exceptions)
endif()
if(HAMILTON_CERES_INCLUDE_DIR)
  target_include_directories(hamilton_test_common SYSTEM INTERFACE "${HAMILTON_CERES_INCLUDE_DIR}")
  target_compile_definitions(hamilton_test_common INTERFACE HAMILTON_HAVE_CERES_JET=1)
endif()

# The precompiled header, built once in its own (empty) target and reused by every test whose
# flags and configuration macros match (not test_ceres_manifold, which adds Ceres' definitions,
# nor the tests that define HAMILTON_NO_UNIT_CHECK or undefine NDEBUG before their includes).
if(HAMILTON_TEST_PCH)
  add_library(hamilton_test_pch OBJECT "${CMAKE_CURRENT_SOURCE_DIR}/support/precompiled.cpp")
  target_link_libraries(hamilton_test_pch PRIVATE hamilton_test_common)
  target_precompile_headers(hamilton_test_pch PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support/precompiled.hpp")
endif()

file(GLOB hamilton_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
foreach(source IN LISTS hamilton_test_sources)
  get_filename_component(name "${source}" NAME_WE)
  if(name STREQUAL "test_ceres_manifold")
    if(NOT TARGET Ceres::ceres)
      message(STATUS "hamilton: Ceres not found, skipping ${name}")
      continue()
    endif()
  endif()
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE hamilton_test_common)
  # A test that sets one of hamilton's configuration macros (or NDEBUG) before its includes must
  # parse the headers itself: the precompiled header was made without it.
  file(STRINGS "${source}" _configures REGEX "^#[ \t]*(define|undef)[ \t]+(NDEBUG|HAMILTON_NO_[A-Z_]+)")
  if(HAMILTON_TEST_PCH AND NOT name STREQUAL "test_ceres_manifold" AND NOT _configures)
    target_precompile_headers(${name} REUSE_FROM hamilton_test_pch)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()
if(TARGET test_ceres_manifold)
  target_link_libraries(test_ceres_manifold PRIVATE Ceres::ceres GTest::gmock)  # gmock: Ceres' manifold matchers
endif()

# Every public header compiled alone (target hamilton_header_check).
include("${PROJECT_SOURCE_DIR}/cmake/HamiltonHeaderCheck.cmake")
