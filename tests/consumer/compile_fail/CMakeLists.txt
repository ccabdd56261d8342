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
  set_tests_properties(compile_fail.${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "${regex}" RESOURCE_LOCK hamilton_build_tree LABELS compile_fail)
endfunction()

# The positive control: a plain test, passes when the build exits 0.
add_executable(compile_fail_control EXCLUDE_FROM_ALL must_not_compile.cpp)
target_compile_definitions(compile_fail_control PRIVATE HAMILTON_COMPILE_FAIL_CASE=0)
target_link_libraries(compile_fail_control PRIVATE hamilton::hamilton hamilton_warnings)
add_test(NAME compile_fail.control
  COMMAND "${CMAKE_COMMAND}" --build "${PROJECT_BINARY_DIR}" --target compile_fail_control --config $<CONFIG>)
set_tests_properties(compile_fail.control PROPERTIES RESOURCE_LOCK hamilton_build_tree LABELS compile_fail)

set(_const_map_write "assignment of read-only location|cannot assign to return value because function .*w.* returns a const value")
hamilton_expect_compile_error(assign_through_const_map 1 "cannot assign through a QuaternionMap<const T>")
hamilton_expect_compile_error(write_coefficient_through_const_map 2 "${_const_map_write}")
hamilton_expect_compile_error(multiply_assign_through_const_map 3 "cannot assign through a QuaternionMap<const T>")
hamilton_expect_compile_error(multiply_float_by_double 4 "mixed scalar types; use cast<T>")
hamilton_expect_compile_error(implicit_double_to_quaternion 5
  "conversion from .*double.* to non-scalar type .*const hamilton::Quaternion<double>.* requested|no viable conversion from .*double.* to .*const hamilton::Quaternion<double>")
hamilton_expect_compile_error(implicit_double_to_quaternion_argument 6
  "invalid initialization of reference of type .*const hamilton::Quaternion<double>&.* from expression of type .*double|no known conversion from .*double.* to .*const hamilton::Quaternion<double>")
