# hamilton_warnings: an internal INTERFACE target carrying the project's own warning flags.
# Linked PRIVATE by tests, benchmarks and examples; never installed or exported.
add_library(hamilton_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(hamilton_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wdouble-promotion -Wundef
    $<$<BOOL:${HAMILTON_WERROR}>:-Werror>)
elseif(MSVC)
  target_compile_options(hamilton_warnings INTERFACE /W4 $<$<BOOL:${HAMILTON_WERROR}>:/WX>)
endif()
