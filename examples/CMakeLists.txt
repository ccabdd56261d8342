# Every examples/*.cpp is one program.
file(GLOB hamilton_example_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(source IN LISTS hamilton_example_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(example_${name} "${source}")
  target_link_libraries(example_${name} PRIVATE hamilton::hamilton hamilton_warnings)
endforeach()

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
