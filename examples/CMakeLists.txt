# Every examples/*.cpp is one program.
# bspline_gyro_fit solves with Ceres (libceres-dev): built only when Ceres is found.
find_package(Ceres QUIET)
file(GLOB hamilton_example_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(source IN LISTS hamilton_example_sources)
  get_filename_component(name "${source}" NAME_WE)
  if(name STREQUAL "bspline_gyro_fit" AND NOT TARGET Ceres::ceres)
    message(STATUS "hamilton: Ceres not found, skipping example_${name}")
    continue()
  endif()
  add_executable(example_${name} "${source}")
  target_link_libraries(example_${name} PRIVATE hamilton::hamilton hamilton_warnings)
endforeach()
if(TARGET example_bspline_gyro_fit)
  target_link_libraries(example_bspline_gyro_fit PRIVATE Ceres::ceres)
endif()

# The README's "hello quaternion" must keep printing what the README says.
if(BUILD_TESTING AND TARGET example_hello_quaternion)
  add_test(NAME example.hello_quaternion COMMAND example_hello_quaternion)
  set_tests_properties(example.hello_quaternion PROPERTIES
    PASS_REGULAR_EXPRESSION "q = \\(0\\.7071, 0\\.0000, 0\\.0000, 0\\.7071\\), x -> \\(-?0\\.0000, 1\\.0000, -?0\\.0000\\)")
endif()

# The README's camera pan: the spline's feed-forward rate must track its own attitude (open loop).
if(BUILD_TESTING AND TARGET example_camera_pan)
  add_test(NAME example.camera_pan COMMAND example_camera_pan)
  set_tests_properties(example.camera_pan PROPERTIES
    PASS_REGULAR_EXPRESSION "tracking error, feed-forward only: [0-9.]+e-0[5-9] rad")
endif()
