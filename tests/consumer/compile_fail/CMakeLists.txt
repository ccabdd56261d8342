# Code that must not compile, tested like {fmt} does: each case of must_not_compile.cpp is one
# CTest test that runs the compiler on it and passes only if the compiler's output says the
# intended reason (PASS_REGULAR_EXPRESSION; a case that compiles prints no such message and
# fails). The positive control, case 0, holds the valid counterpart of every case and must
# compile, so the cases cannot fail because of a typo or a missing include.
#
# Each test runs the compiler itself (-fsyntax-only: every case fails in the front end), with the
# flags of the build: hamilton's and Eigen's include paths, the project's warnings, the build
# type's flags and the C++ standard. So the cases run in parallel with each other and with the
# rest of the suite, without a lock on the build tree (a `cmake --build` per case had to run
# them one at a time: 24 × 3.7 s, the suite's critical path). Added by the top-level
# CMakeLists.txt when hamilton's tests are on; GCC and Clang only.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  message(STATUS "hamilton: compile-fail tests need GCC or Clang, skipped")
  return()
endif()

if(CMAKE_CXX_STANDARD)
  set(_hamilton_cf_standard "-std=c++${CMAKE_CXX_STANDARD}")
else()
  set(_hamilton_cf_standard "-std=c++17")
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" _hamilton_cf_config)
separate_arguments(_hamilton_cf_flags UNIX_COMMAND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_hamilton_cf_config}}")
set(_hamilton_cf_source "${CMAKE_CURRENT_SOURCE_DIR}/must_not_compile.cpp")
set(_hamilton_cf_includes "-I${PROJECT_SOURCE_DIR}/include"
    "-isystem$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,$<SEMICOLON>-isystem>")

# hamilton_compile_case(TEST CASE [extra compiler arguments...]): a test that compiles case CASE.
function(hamilton_compile_case test case)
  add_test(NAME compile_fail.${test}
    COMMAND "${CMAKE_CXX_COMPILER}" ${_hamilton_cf_flags} ${_hamilton_cf_standard} ${_hamilton_cf_includes}
            "$<TARGET_PROPERTY:hamilton_warnings,INTERFACE_COMPILE_OPTIONS>" ${ARGN}
            -DHAMILTON_COMPILE_FAIL_CASE=${case} -fsyntax-only "${_hamilton_cf_source}"
    COMMAND_EXPAND_LISTS)
  set_tests_properties(compile_fail.${test} PROPERTIES LABELS compile_fail)
endfunction()

# hamilton_expect_compile_error(NAME CASE REGEX [extra compiler arguments...]): regexes cover g++
# and clang++ wording; quote characters are matched by ".*" (g++ prints ASCII or multi-byte
# Unicode quotes by locale).
function(hamilton_expect_compile_error name case regex)
  hamilton_compile_case(${name} ${case} ${ARGN})
  set_tests_properties(compile_fail.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()

# The positive control: passes when the compiler exits 0.
hamilton_compile_case(control 0)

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
  "ignoring return value of .*normalized.*nodiscard|ignoring return value of function declared with .*nodiscard"
  -Werror=unused-result)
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

# C++14: one readable #error from detail/config.hpp comes first, without the project's warnings.
add_test(NAME compile_fail.cxx14
  COMMAND "${CMAKE_CXX_COMPILER}" -std=c++14 ${_hamilton_cf_includes} -DHAMILTON_COMPILE_FAIL_CASE=0 -fsyntax-only
          "${_hamilton_cf_source}"
  COMMAND_EXPAND_LISTS)
set_tests_properties(compile_fail.cxx14 PROPERTIES
  PASS_REGULAR_EXPRESSION "error: .*hamilton needs C\\+\\+17 or later" LABELS compile_fail)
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
