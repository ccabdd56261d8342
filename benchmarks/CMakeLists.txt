# Every benchmarks/bench_*.cpp is one Google Benchmark executable. A file that defines its own
# main() (to print ratio tables) says so with the marker "hamilton-bench: custom-main".
find_package(benchmark REQUIRED)

# bench_peers compares with GLM (header-only, libglm-dev): built only when GLM is found.
find_path(HAMILTON_GLM_INCLUDE_DIR glm/glm.hpp)

file(GLOB hamilton_bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(source IN LISTS hamilton_bench_sources)
  get_filename_component(name "${source}" NAME_WE)
  if(name STREQUAL "bench_peers" AND NOT HAMILTON_GLM_INCLUDE_DIR)
    message(STATUS "hamilton: GLM not found (glm/glm.hpp): bench_peers is not built")
    continue()
  endif()
  add_executable(${name} "${source}")
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE hamilton::hamilton hamilton_warnings benchmark::benchmark)
  file(STRINGS "${source}" custom_main REGEX "hamilton-bench: custom-main")
  if(NOT custom_main)
    target_link_libraries(${name} PRIVATE benchmark::benchmark_main)
  endif()
endforeach()

# The attitude-loop benchmark runner (the README's main job): its own main and options
# (--duration, --paced, --spin-us, --float, --json), so no benchmark_main. Its sources live in
# attitude_loop/, one concern a file; tests/support/ holds coning_oracle.hpp, the analytic coning truth
# shared with tests/test_coning.cpp.
add_executable(attitude_loop attitude_loop/main.cpp)
target_include_directories(attitude_loop PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/attitude_loop" "${CMAKE_CURRENT_SOURCE_DIR}"
  "${PROJECT_SOURCE_DIR}/tests/support")
target_link_libraries(attitude_loop PRIVATE hamilton::hamilton hamilton_warnings)

# GLM's headers as system headers: its code is not held to hamilton's warning flags.
if(TARGET bench_peers)
  target_include_directories(bench_peers SYSTEM PRIVATE "${HAMILTON_GLM_INCLUDE_DIR}")
endif()

# SO(3) sampling runner (covering radius, min separation, generation time per method; --quick,
# --json FILE): its own main, no Google Benchmark.
add_executable(so3_sampling so3_sampling.cpp)
target_include_directories(so3_sampling PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(so3_sampling PRIVATE hamilton::hamilton hamilton_warnings)

# The build type in the JSON of the programs that write one (machine.hpp), for the figures' captions.
foreach(target IN ITEMS attitude_loop so3_sampling bench_attitude_batch)
  target_compile_definitions(${target} PRIVATE "HAMILTON_BENCH_BUILD_TYPE=\"$<CONFIG>\"")
endforeach()
