# Code that must not compile, tested like {fmt} does: each case of must_not_compile.cpp is an
# executable excluded from the default build, and its CTest test builds it and passes only if
# the compiler's output says the intended reason (PASS_REGULAR_EXPRESSION; a case that compiles
# prints no such message and fails). The positive control, case 0, holds the valid counterpart
# of every case and must build, so the cases cannot fail because of a typo or a missing include.
# Added by the top-level CMakeLists.txt when hamilton's tests are on.

# hamilton_expect_compile_error(NAME CASE REGEX): regexes cover g++ and clang++ wording; quote
# characters are matched by ".*" (g++ prints ASCII or multi-byte Unicode quotes by locale).
function(hamilton_expect_compile_error name case regex)
  set(target compile_fail_${name})
  add_executable(${target} EXCLUDE_FROM_ALL must_not_compile.cpp)
  target_compile_definitions(${target} PRIVATE HAMILTON_COMPILE_FAIL_CASE=${case})
  target_link_libraries(${target} PRIVATE hamilton::hamilton hamilton_warnings)
  add_test(NAME compile_fail.${name}
    COMMAND "${CMAKE_COMMAND}" --build "${PROJECT_BINARY_DIR}" --target ${target} --config $<CONFIG>)
  # Builds of one tree must not run concurrently (ctest -j).
  # COST: started first, so that their serial chain runs beside the rest of the suite (ctest -j).
  set_tests_properties(compile_fail.${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "${regex}" RESOURCE_LOCK hamilton_build_tree LABELS compile_fail COST 1000)
endfunction()

# The positive control: a plain test, passes when the build exits 0.
add_executable(compile_fail_control EXCLUDE_FROM_ALL must_not_compile.cpp)
target_compile_definitions(compile_fail_control PRIVATE HAMILTON_COMPILE_FAIL_CASE=0)
target_link_libraries(compile_fail_control PRIVATE hamilton::hamilton hamilton_warnings)
add_test(NAME compile_fail.control
  COMMAND "${CMAKE_COMMAND}" --build "${PROJECT_BINARY_DIR}" --target compile_fail_control --config $<CONFIG>)
set_tests_properties(compile_fail.control PROPERTIES RESOURCE_LOCK hamilton_build_tree LABELS compile_fail COST 2000)

set(_const_map_write "assignment of read-only location|cannot assign to return value because function .*w.* returns a const value")
hamilton_expect_compile_error(assign_through_const_map 1 "cannot assign through a QuaternionMap<const T>")
hamilton_expect_compile_error(write_coefficient_through_const_map 2 "${_const_map_write}")
hamilton_expect_compile_error(multiply_assign_through_const_map 3 "cannot assign through a QuaternionMap<const T>")
hamilton_expect_compile_error(multiply_float_by_double 4 "mixed scalar types; use cast<T>")
hamilton_expect_compile_error(implicit_double_to_quaternion 5
  "conversion from .*double.* to non-scalar type .*const hamilton::Quaternion<double>.* requested|no viable conversion from .*double.* to .*const hamilton::Quaternion<double>")
hamilton_expect_compile_error(implicit_double_to_quaternion_argument 6
  "invalid initialization of reference of type .*const hamilton::Quaternion<double>&.* from expression of type .*double|no known conversion from .*double.* to .*const hamilton::Quaternion<double>")

# [[nodiscard]]: a discarded pure result is an error when -Werror=unused-result is on.
hamilton_expect_compile_error(discard_normalized 7
  "ignoring return value of .*normalized.*nodiscard|ignoring return value of function declared with .*nodiscard")
target_compile_options(compile_fail_discard_normalized PRIVATE -Werror=unused-result)
# Integer scalars (CTAD from integer literals) are rejected with a message naming the fix.
set(_hamilton_floating_message "the scalar type must be floating-point .*use Quaternion<double>\\(1, 0, 0, 0\\) or 1.0 literals")
hamilton_expect_compile_error(ctad_integer_quaternion 8 "${_hamilton_floating_message}")
# Mixed scalars in the rotation, integration and loop functions: the algebra's message.
hamilton_expect_compile_error(rotate_float_by_double_vector 9 "mixed scalar types; use cast<T>")
hamilton_expect_compile_error(integrate_float_with_double_rate 10 "mixed scalar types; use cast<T>")
hamilton_expect_compile_error(axis_angle_float_axis_double_angle 11 "mixed scalar types; use cast<T>")
hamilton_expect_compile_error(loop_float_with_double_rate 12 "mixed scalar types; use cast<T>")
# The x y z w view is never confused with raw memory or with the w x y z view.
hamilton_expect_compile_error(xyzw_map_implicit_from_pointer 13
  "conversion from .*double.* to non-scalar type .*QuaternionMapXyzw<double>.* requested|no viable conversion from .*double.* to .*QuaternionMapXyzw<double>")
hamilton_expect_compile_error(wxyz_map_from_xyzw_map 14
  "no matching function for call to .*QuaternionMap<double>::QuaternionMap\\(.*QuaternionMapXyzw<double>|no matching constructor for initialization of .*QuaternionMap<double>")
hamilton_expect_compile_error(xyzw_map_assign_raw_buffer 15
  "no match for .*operator=.*QuaternionMapXyzw<double>.*double|no viable overloaded '='")

# C++14: one readable #error from detail/config.hpp comes first. Built without hamilton::hamilton
# (whose cxx_std_17 would raise the standard) and without Werror flags.
add_executable(compile_fail_cxx14 EXCLUDE_FROM_ALL must_not_compile.cpp)
target_compile_definitions(compile_fail_cxx14 PRIVATE HAMILTON_COMPILE_FAIL_CASE=0)
target_include_directories(compile_fail_cxx14 PRIVATE "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(compile_fail_cxx14 PRIVATE Eigen3::Eigen)
set_target_properties(compile_fail_cxx14 PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
add_test(NAME compile_fail.cxx14
  COMMAND "${CMAKE_COMMAND}" --build "${PROJECT_BINARY_DIR}" --target compile_fail_cxx14 --config $<CONFIG>)
set_tests_properties(compile_fail.cxx14 PROPERTIES
  PASS_REGULAR_EXPRESSION "error: .*hamilton needs C\\+\\+17 or later" RESOURCE_LOCK hamilton_build_tree LABELS compile_fail)
# Assigning through a read-only rigid-transform view.
hamilton_expect_compile_error(assign_through_const_transform_map 30 "cannot assign through a RigidTransformMap<const T>")
# update_increments on a batch view without the previous-increment arrays (a null dereference
# once): the rates-only view type has no such update.
hamilton_expect_compile_error(batch_rates_view_update_increments 31 "update_increments needs the previous-increment arrays")
# A float vector into a double AttitudeFilter (issue 17, point 18): the mixed-scalar message, not
# 83 lines of Eigen internals.
hamilton_expect_compile_error(filter_propagate_float_rate 50 "mixed scalar types; use cast<T>")
hamilton_expect_compile_error(filter_update_float_direction 51 "mixed scalar types; use cast<T>")
# Eigen and Sophus habits (issue 17, point 18): one message naming the function to call.
hamilton_expect_compile_error(quaternion_times_vector 52 "q \\* v is not a rotation; use rotate\\(q, v\\)")
hamilton_expect_compile_error(transform_times_point 53 "T \\* p is not defined; use transform\\(T, p\\)")
hamilton_expect_compile_error(rigid_transform_from_isometry 54 "RigidTransform\\(iso\\) is not a conversion; use from_eigen\\(iso\\)")
