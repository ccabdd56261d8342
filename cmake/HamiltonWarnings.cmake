# hamilton_warnings: an internal INTERFACE target carrying the project's own warning flags.
# Linked PRIVATE by tests, benchmarks and examples; never installed or exported.
add_library(hamilton_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(hamilton_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wdouble-promotion -Wundef
    $<$<BOOL:${HAMILTON_WERROR}>:-Werror>)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # GoogleTest's TYPED_TEST_SUITE(Suite, Types) passes nothing to its trailing "..." (the
    # optional name generator); clang's -Wpedantic flags that before C++20. Nothing else is lost.
    target_compile_options(hamilton_warnings INTERFACE -Wno-gnu-zero-variadic-macro-arguments)
  endif()
elseif(MSVC)
  target_compile_options(hamilton_warnings INTERFACE /W4 $<$<BOOL:${HAMILTON_WERROR}>:/WX>)
endif()
